#include "kleg/solvers/ipm/centrality_correctors.h"

#include <algorithm>

namespace kleg {
namespace {

void swapSteps(Step& a, Step& b) {
  a.dx.swap(b.dx), a.ds.swap(b.ds), a.dy.swap(b.dy);
  a.dzl.swap(b.dzl), a.dzu.swap(b.dzu), a.dvl.swap(b.dvl), a.dvu.swap(b.dvu);
}

void swapTerms(PerBound& a, PerBound& b) {
  a.lower_x.swap(b.lower_x), a.upper_x.swap(b.upper_x), a.lower_s.swap(b.lower_s), a.upper_s.swap(b.upper_s);
}

}  // namespace

StepFractions fractionsToBoundary(const Bounds& bounds, const Iterate& point, const Step& step, double tau) {
  StepFractions f;
  bounds.forEachByFamily(point.x, point.s, [&](const Bound& b) {
    const double dgap = step.dgap(b);
    if (dgap < 0.0) f.primal = std::min(f.primal, -tau * b.gap / dgap);
    const double z = point.z(b), dz = step.dz(b);
    if (dz < 0.0 && z > 0.0) f.dual = std::min(f.dual, -tau * z / dz);
  });
  return f;
}

CentralityCorrectors::CentralityCorrectors(const IpmOptions& options, int n, int m) : options_(options) {
  if (options.max_centrality_correctors <= 0) return;
  kept_.setZero(n, m);
  trial_cross_.setZero(n, m);
  trial_.allocate(n, m);  // written whole by each solve
}

const PerBound& CentralityCorrectors::improve(NewtonSystem& newton, const Bounds& bounds, const Iterate& point,
                                              double mu, double tau, const PerBound& cross, Step& step,
                                              int& accepted) {
  accepted = 0;
  if (options_.max_centrality_correctors <= 0) return cross;
  const PerBound* terms = &cross;
  StepFractions alpha = fractionsToBoundary(bounds, point, step, tau);
  if (alpha.smaller() >= options_.centrality_threshold) return cross;
  const double lowest = options_.centrality_beta_min * mu, highest = options_.centrality_beta_max * mu;
  for (int k = 0; k < options_.max_centrality_correctors && alpha.smaller() < 1.0; ++k) {
    const double primal = std::min(1.0, alpha.primal + options_.centrality_step_increase);
    const double dual = std::min(1.0, alpha.dual + options_.centrality_step_increase);
    // The products at the longer trial step, projected into [β_min μ, β_max μ]:
    // the difference joins the right-hand side of z gap = μ, that is, comes
    // off Mehrotra's terms.
    bounds.forEachByFamily(point.x, point.s, [&](const Bound& b) {
      const double w = (b.gap + primal * step.dgap(b)) * (point.z(b) + dual * step.dz(b));
      const double correction = std::max(std::clamp(w, lowest, highest) - w, -highest);
      trial_cross_[b] = (*terms)[b] - correction;
    });
    newton.computeStep(point, {mu, point.c, trial_cross_, nullptr, true}, trial_);
    const StepFractions corrected = fractionsToBoundary(bounds, point, trial_, tau);
    const double target = std::min(primal, dual);
    if (corrected.smaller() < alpha.smaller() + options_.centrality_acceptance * (target - alpha.smaller())) break;
    swapSteps(step, trial_);
    swapTerms(kept_, trial_cross_);
    terms = &kept_;
    alpha = corrected;
    ++accepted;
  }
  return *terms;
}

}  // namespace kleg
