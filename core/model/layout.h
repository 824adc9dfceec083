#pragma once
/// Where every physical quantity lives in the decision vector x: the knot
/// states, the forces and footholds of the contact schedule, the phase
/// durations when they are variables.

#include <memory>
#include <vector>

#include "kleg/core/model/air_run.h"
#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/interval_step.h"

namespace kleg {

/// Where the force and the foothold of one leg in contact on one interval live.
struct ContactIndex {
  int force;     ///< F_λ,i
  int foothold;  ///< S_λ(i)
};

/// The L1 slacks of one reach row of a foot held from a receding window's
/// start (core/problem/elastic_start.h).
struct StartSlackIndex {
  int plus = -1;   ///< s⁺ in x: the row's value above its box
  int minus = -1;  ///< s⁻ in x: below it
  int interval = 0;  ///< the row's interval; the pair belongs to its knot's stage
  int leg = 0;
  int axis = 0;  ///< of the reach box
};

/// Indices of the physical quantities in the decision vector.
struct Layout {
  int knot_count = 0;      ///< N + 1
  int interval_count = 0;  ///< N
  int leg_count = 0;       ///< K
  double dt = 0.0;
  int com = 0;      ///< c_i at com + 3i
  int lin_mom = 0;  ///< l_i at lin_mom + 3i
  int ang_mom = 0;  ///< k_i at ang_mom + 3i; −1 for point_mass, which has no k
  int orientation = -1;  ///< θ_i = (roll, pitch, yaw) at orientation + 3i (rigid_body); −1 otherwise
  /// d_p of the p-th span at duration + p when the phase durations are
  /// variables (gait.optimize_durations); −1 while they are fixed.
  int duration = -1;
  std::vector<int> force;         ///< F_λ,i at force[i·K + λ]; −1 off contact
  std::vector<int> foothold;      ///< S of run r at foothold[r]
  /// P_λ,j at swing[j·K + λ] (robot.swing: optimized); −1 where P is not a
  /// variable, and empty with drawn swings.
  std::vector<int> swing;
  /// Every air run of the schedule with optimized swings; empty otherwise.
  std::vector<AirRun> air_runs;
  /// Per reach row of a foot held from the start over its first contact
  /// run (task.elastic_start), its slacks; empty otherwise.
  std::vector<StartSlackIndex> start_slacks;
  std::vector<PhaseSpan> spans;
  std::shared_ptr<const ContactSchedule> schedule;
  /// Per constraint block, in the problem's order: the index of the phase
  /// that added it, −1 for the assembler's own (boundary conditions, terrain).
  std::vector<int> constraint_phase;

  int comIndex(int knot) const { return com + 3 * knot; }
  int linMomIndex(int knot) const { return lin_mom + 3 * knot; }
  int angMomIndex(int knot) const { return ang_mom + 3 * knot; }
  int orientationIndex(int knot) const { return orientation + 3 * knot; }
  bool hasAngularMomentum() const { return ang_mom >= 0; }
  bool hasOrientation() const { return orientation >= 0; }
  int forceIndex(int interval, int leg) const { return force[static_cast<std::size_t>(interval * leg_count + leg)]; }
  /// S_λ(i), or −1 when λ is off contact on interval i.
  int footholdIndex(int interval, int leg) const {
    const int run = schedule->runAt(interval, leg);
    return run < 0 ? -1 : foothold[static_cast<std::size_t>(run)];
  }
  ContactIndex contactIndex(int interval, int leg) const {
    return {forceIndex(interval, leg), footholdIndex(interval, leg)};
  }
  /// P_λ,j, or −1 where it is not a variable.
  int swingIndex(int knot, int leg) const {
    return swing.empty() ? -1 : swing[static_cast<std::size_t>(knot * leg_count + leg)];
  }
  /// Where the foot of an air run is at a knot j = a..b+1: S_lift at a, S_touch
  /// at b+1 where the run has them, else P_λ,j (−1 where none).
  int airFootIndex(const AirRun& run, int knot) const {
    if (knot == run.first && run.lift >= 0) return foothold[static_cast<std::size_t>(run.lift)];
    if (knot == run.last + 1 && run.touch >= 0) return foothold[static_cast<std::size_t>(run.touch)];
    return swingIndex(knot, run.leg);
  }
  bool hasDurations() const { return duration >= 0; }
  /// The length of interval i: Δt, or h_p = d_p / n_p of its phase.
  IntervalStep step(int interval) const {
    IntervalStep step{dt, -1, 0.0};
    if (duration < 0) return step;
    for (std::size_t p = 0; p < spans.size(); ++p) {
      if (interval < spans[p].first_interval || interval >= spans[p].end_interval) continue;
      step.duration = duration + static_cast<int>(p);
      step.per_duration = 1.0 / static_cast<double>(spans[p].intervalCount());
    }
    return step;
  }
  /// t_i of every knot from the plan's start [s]: iΔt, or, with variable
  /// durations, the steps at x before knot i summed.
  std::vector<double> knotTimes(const double* x) const {
    std::vector<double> times;
    double clock = 0.0;
    for (int i = 0; i < knot_count; ++i) {
      times.push_back(hasDurations() ? clock : i * dt);
      if (i < interval_count) clock += step(i).at(x);
    }
    return times;
  }
};

}  // namespace kleg
