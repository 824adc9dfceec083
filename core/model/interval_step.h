#pragma once
/// The length of one interval in the dynamics rows (5)–(8): the grid's Δt,
/// or, where the phase durations are decision variables
/// (gait.optimize_durations), h_p = d_p / n_p for the phase p of n_p
/// intervals that holds the interval. h is linear in d_p, so ∂h/∂d_p = 1/n_p
/// and ∂²h/∂d_p² = 0.

namespace kleg {

struct IntervalStep {
  double dt = 0.0;            ///< Δt [s], the length while the durations are fixed
  int duration = -1;          ///< index of d_p in x; −1: the length is Δt
  double per_duration = 0.0;  ///< ∂h/∂d_p = 1/n_p

  bool variable() const { return duration >= 0; }
  /// h at x [s].
  double at(const double* x) const { return duration < 0 ? dt : x[duration] * per_duration; }
};

}  // namespace kleg
