#include "kleg/solvers/ipm/filter.h"

#include <algorithm>
#include <cmath>

namespace kleg {

void Filter::setLimits(double theta0) {
  theta_max_ = options_.theta_max_fact * std::max(1.0, theta0);
  theta_min_ = options_.theta_min_fact * std::max(1.0, theta0);
}

bool Filter::accepts(double theta, double phi) const {
  if (theta > theta_max_) return false;
  for (const auto& [ft, fp] : entries_)
    if (theta >= ft && phi >= fp) return false;
  return true;
}

void Filter::add(double theta, double phi) {
  entries_.emplace_back((1.0 - options_.gamma_theta) * theta, phi - options_.gamma_phi * theta);
}

bool Filter::switching(double alpha, double theta0, double slope) const {
  return slope < 0.0 && theta0 <= theta_min_ &&
         alpha * std::pow(-slope, options_.s_phi) > options_.delta * std::pow(theta0, options_.s_theta);
}

bool Filter::armijo(double phi, double phi0, double alpha, double slope) const {
  return phi <= phi0 + options_.eta_phi * alpha * slope;
}

bool Filter::sufficientDecrease(double theta, double phi, double theta0, double phi0) const {
  return theta <= (1.0 - options_.gamma_theta) * theta0 || phi <= phi0 - options_.gamma_phi * theta0;
}

double Filter::minimumStep(double theta0, double slope) const {
  const IpmOptions& o = options_;
  if (!(slope < 0.0)) return o.alpha_min_frac * o.gamma_theta;
  return o.alpha_min_frac *
         std::min({o.gamma_theta, o.gamma_phi * theta0 / -slope,
                   o.delta * std::pow(theta0, o.s_theta) / std::pow(-slope, o.s_phi)});
}

}  // namespace kleg
