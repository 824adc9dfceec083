#pragma once
/// The body's timing along its path (docs/model.md, References): a progress σ(t) from
/// rest at the start to rest at the goal over the horizon, |σ̈| ≤ μ g0, the
/// phase durations as written, under which every contact run has ground in
/// reach at each of its knots: at t_i the leg's reach box, beside the pose
/// the path has at σ(t_i), holds a foothold cell (with optimized swings the
/// lift-off knot's box too, as the snapping asks).
///
/// The minimum-jerk timing is kept whenever the box of every run at its
/// middle t_mid holds ground, as the snapping asks (foothold_snapping.h), so
/// a plan it already serves is unchanged. Otherwise a dynamic program over the
/// knots searches the profiles of constant acceleration per interval on a
/// grid: σ_i in steps δσ = L/K, speeds in steps δv = 2δσ/Δt and accelerations
/// in steps δa = 2δσ/Δt² up to ⌊μ g0/δa⌋ δa, K the least count with
/// δσ ≤ kProgressStep and δa ≤ μ g0. Of the profiles whose knots all have
/// ground it returns the one nearest the minimum-jerk knots in Σ_i (σ_i −
/// σ_mj,i)². Speeds stay under kSpeedFactor times the mean speed L/T.
///
/// On stepping stones the minimum-jerk timing is kept only while every run's
/// nominal foothold at t_mid also lies near room on a stone (a quarter of the
/// leg's reach b^x); else the same program asks every run's nominal foothold
/// at t_mid to stand on a stone, planner.stone_margin inside its edge, and
/// adds to the cost how far each lies from its stone's middle and how much
/// the speed changes, so that the steps land on the stones in turn at a
/// steady walk. Without such a timing the minimum-jerk one stays, and the
/// stone choice (stone_choice.h) moves the footholds.

#include <optional>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/terrain_pass/body_timing.h"
#include "kleg/core/terrain_pass/ground_cells.h"
#include "kleg/core/terrain_pass/timed_path.h"

namespace kleg {

struct Scenario;

/// The grid step of the progress the search walks [m].
constexpr double kProgressStep = 0.002;
/// The fastest the search lets the body move, in mean speeds L/T.
constexpr double kSpeedFactor = 3.0;
/// The most grid states (knots × positions × speeds) the search visits; a
/// longer walk keeps the minimum-jerk timing.
constexpr double kMaxTimingStates = 2.0e7;

/// The timing of `path` (a walk, not a point) under which every contact run
/// of `schedule` has ground in reach at each of its knots: the path's own
/// minimum-jerk timing when it serves, when the durations are optimized (the
/// optimizer times the walk) or when the grid would pass kMaxTimingStates, else the searched one nearest it; nothing when the
/// search finds none.
std::optional<BodyTiming> chooseTiming(const Scenario& scenario, const ContactSchedule& schedule,
                                       const TimedPath& path, const GroundCells& cells);

}  // namespace kleg
