#pragma once
/// How far along its path the body is at each time: the arc length σ(t)
/// travelled by t, from σ(0) = 0 to σ(T) = L, at rest at both ends. Either
/// the minimum-jerk profile σ(t) = L s(t/T), s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, or a
/// profile with one constant acceleration a_i on each interval of the knots
/// t_i = iΔt,
///   σ(t) = σ_i + v_i (t − t_i) + a_i (t − t_i)²/2,  v_{i+1} = v_i + a_i Δt,
/// which keeps |σ̈| within a bound exactly between the knots too.

#include <vector>

namespace kleg {

class BodyTiming {
 public:
  /// σ(t) = L s(t/T).
  static BodyTiming minimumJerk(double length, double horizon);
  /// Knot progress σ_i and speeds v_i (i = 0 … N) and the accelerations a_i
  /// of the N intervals of `dt` [m, m/s, m/s²].
  static BodyTiming piecewise(std::vector<double> progress, std::vector<double> speed,
                              std::vector<double> acceleration, double dt);

  double progress(double t) const;  ///< σ(t) [m], clamped to [0, L]
  double rate(double t) const;      ///< σ̇(t) [m/s], 0 outside [0, T]
  bool isMinimumJerk() const { return progress_.empty(); }
  /// The largest |a_i| (0 for the minimum-jerk profile, whose σ̈ is L s″/T²) [m/s²].
  double largestAcceleration() const;
  /// The largest σ̇: 15L/(8T) for the minimum-jerk profile, the largest v_i else [m/s].
  double fastest() const;

 private:
  BodyTiming() = default;
  /// The interval holding t and the time since its knot.
  std::pair<std::size_t, double> interval(double t) const;

  double length_ = 0.0, horizon_ = 0.0;
  double dt_ = 0.0;
  std::vector<double> progress_, speed_, acceleration_;  ///< empty: minimum jerk
};

}  // namespace kleg
