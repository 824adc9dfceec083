#pragma once
/// Edges and kinks of piecewise terrains, smoothed so that the height is C³:
/// the friction rows of the NLP use the surface frame, whose second derivative
/// needs h up to third order, so h, ∇h, ∇²h and the third derivatives must all
/// be continuous for the solver to see a smooth problem.

namespace kleg {

/// Width of the band over which a terrain edge or kink is smoothed [m]. The
/// band is centred on the edge: ± half of it on either side.
constexpr double kEdgeSmoothingWidth = 0.005;

/// A function of one coordinate d [m] and its first three derivatives.
struct EdgeProfile {
  double value = 0.0;
  double d1 = 0.0;  ///< d/dd
  double d2 = 0.0;  ///< d²/dd²
  double d3 = 0.0;  ///< d³/dd³
};

/// The profile times a constant (a step of height a, a ramp of grade a).
inline EdgeProfile operator*(double a, const EdgeProfile& p) { return {a * p.value, a * p.d1, a * p.d2, a * p.d3}; }

/// The unit step at d = 0: 0 for d ≤ −w/2, 1 for d ≥ w/2, and across the band
/// the degree-7 smoothstep S(s) = 35s⁴ − 84s⁵ + 70s⁶ − 20s⁷ with s = d/w + ½,
/// whose first three derivatives vanish at both ends of the band (S′ = 140 s³(1 − s)³).
EdgeProfile smoothUnitStep(double d, double width = kEdgeSmoothingWidth);

/// The kink max(0, d) smoothed over the same band: the integral of the unit
/// step, w·(7s⁵ − 14s⁶ + 10s⁷ − 2.5s⁸) inside the band. It is exactly 0 for
/// d ≤ −w/2 and exactly d for d ≥ w/2 (S is symmetric about s = ½, so its
/// integral over the band is w/2).
EdgeProfile smoothRamp(double d, double width = kEdgeSmoothingWidth);

}  // namespace kleg
