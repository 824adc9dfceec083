#pragma once
/// The filter of kleg-ipm's line search (Wächter & Biegler 2006, §2.3;
/// Ipopt's FilterLSAcceptor): pairs (θ, φ) of feasibility and barrier
/// objective that a trial point must improve on, its limits θ_max and
/// θ_min, and the tests a trial point passes to be accepted.

#include <cstddef>
#include <utility>
#include <vector>

#include "kleg/solvers/ipm/ipm_options.h"

namespace kleg {

class Filter {
 public:
  /// The margins and the switching condition's constants from `options`.
  explicit Filter(const IpmOptions& options) : options_(options) {}

  /// θ_max and θ_min for a start of feasibility θ₀.
  void setLimits(double theta0);
  double thetaMax() const { return theta_max_; }
  double thetaMin() const { return theta_min_; }
  /// Room for `count` entries, so that add() does not allocate.
  void reserve(std::size_t count) { entries_.reserve(count); }

  /// θ ≤ θ_max and no entry dominates (θ, φ): every entry has θ or φ above.
  bool accepts(double theta, double phi) const;
  /// Adds the pair (θ, φ) with its margins: ((1 − γ_θ) θ, φ − γ_φ θ).
  void add(double theta, double phi);
  void clear() { entries_.clear(); }
  std::size_t size() const { return entries_.size(); }

  /// The switching condition at the step α from (θ₀, slope ∇φᵀd):
  /// slope < 0, θ₀ ≤ θ_min and α (−slope)^s_φ > δ θ₀^s_θ; then the step
  /// must pass armijo() (an f-type step), else sufficientDecrease().
  bool switching(double alpha, double theta0, double slope) const;
  /// φ ≤ φ₀ + η_φ α slope.
  bool armijo(double phi, double phi0, double alpha, double slope) const;
  /// θ ≤ (1 − γ_θ) θ₀ or φ ≤ φ₀ − γ_φ θ₀.
  bool sufficientDecrease(double theta, double phi, double theta0, double phi0) const;
  /// The least step α_min where the conditions above can still hold.
  double minimumStep(double theta0, double slope) const;

 private:
  const IpmOptions& options_;
  std::vector<std::pair<double, double>> entries_;
  double theta_max_ = 0.0, theta_min_ = 0.0;
};

}  // namespace kleg
