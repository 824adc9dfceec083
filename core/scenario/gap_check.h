#pragma once
/// Before any solve: can the gait carry the body over a gap at all? On the
/// discrete model a reach row of interval i holds at the knot c_i only, so a
/// leg down at knot i keeps the CoM out of the band
///   G0 − r^x + h < c_i^x < G1 − r^x − h   (h = b^x |cos ψ| + b^y |sin ψ|)
/// of the gap from G0 to G1 (its foot stands before G0 or after G1, within
/// its box). The CoM jumps a band only between knots at which no leg that
/// band holds is down: from the last such knot before to the first after,
/// (n + 1)Δt for n knots in the air. A timing at rest at both ends with
/// |σ̈| ≤ μ g0 over the straight walk of length D moves at most v_max =
/// min(μ g0 T/2, √(μ g0 D)), and with a force limit the momentum bounds each
/// step further (knot_steps.h). The check walks the knots keeping the set of
/// CoM positions along x these bounds leave (intervals), and refuses when
/// the goal is not among them at the last knot. A gait with one front foot
/// always down (a plain trot) so crosses w ≤ 2h + v_max Δt, one with flights
/// of t_f between its pairs w ≤ 2h + v_max (t_f + Δt). A necessary condition
/// only, of the timings the terrain pass searches (timing_search.h).

#include <optional>
#include <string>
#include <vector>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// Why the check does not apply, or empty when it does: a gap terrain under
/// the terrain pass, no no-go regions (the walk is the straight line), a
/// fixed heading, the durations as written, a fresh start, built-in phases.
std::string gapCheckSkipped(const Scenario& scenario);

/// What the gait cannot cross: the legs whose band no timing passes, the
/// gap, the widest gap they cross and what would cross this one.
struct GapVerdict {
  std::vector<int> legs;
  double near_edge = 0.0, far_edge = 0.0;  ///< G0, G1 [m]
  double crossable = 0.0;                  ///< 2h + v_max (n + 1)Δt [m]
  double reach = 0.0;                      ///< 2h [m]
  double speed = 0.0;                      ///< v_max [m/s]
  double air = 0.0;                        ///< (n + 1)Δt, the longest the legs leave the band free [s]
  std::string message;                     ///< the one-line refusal
};

/// Nothing when the check does not apply or the gait crosses every gap.
/// `speed_limit` lowers v_max to the fastest a searched timing moves.
std::optional<GapVerdict> gapVerdict(const Scenario& scenario, const ContactSchedule& schedule,
                                     double speed_limit = kInfinity);

/// Once the gait is built: InputError at environment.terrain when the gait cannot cross.
void checkGapCrossing(const Scenario& scenario);

}  // namespace kleg
