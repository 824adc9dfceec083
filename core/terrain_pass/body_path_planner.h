#pragma once
/// The CoM's path from task.start to task.goal inside the planning area:
/// OMPL's search over SE(2), whose validity checker asks Traversability
/// (waypoint_search.h; OMPL is owned by ompl/ alone, STYLE 11), its path
/// simplified, smoothed and timed over the horizon (TimedPath).
///
/// OMPL's seed generator and log level are process-wide: a planner holds a
/// lock on them from construction to destruction, so one plans at a time. It
/// re-seeds the generator with planner.seed before it builds its planner and
/// simplifier, so the same scenario and seed give the same path whenever the
/// planner finishes by itself (a non-optimizing planner stops at its first
/// solution; an optimizing one after kOptimizingIterations iterations) before
/// planner.time_limit. Planners whose OMPL specification says multithreaded
/// (PRM, PRMstar) search in two threads and repeat only up to thread timing.

#include <Eigen/Core>
#include <memory>

#include "kleg/core/terrain_pass/oriented_box.h"
#include "kleg/core/terrain_pass/timed_path.h"
#include "kleg/core/terrain_pass/traversability.h"
#include "kleg/core/terrain_pass/waypoint_search.h"

namespace kleg {

struct Scenario;

class BodyPathPlanner {
 public:
  /// Sets up planner.planner (a name in terrainPassPlanners()) over the
  /// poses of `area` the traversability test accepts. Both must outlive it.
  BodyPathPlanner(const Scenario& scenario, const OrientedBox& area, const Traversability& traversability);
  ~BodyPathPlanner();
  BodyPathPlanner(const BodyPathPlanner&) = delete;
  BodyPathPlanner& operator=(const BodyPathPlanner&) = delete;

  /// The timed body path, its height nominal_height above the mean ground
  /// under the feet; nullptr when the planner finds none within
  /// planner.time_limit. Start and goal closer than kPointPathLength give the
  /// standing path, without planning.
  std::shared_ptr<const TimedPath> plan();

 private:
  const Scenario& scenario_;
  const Traversability& traversability_;
  std::unique_ptr<WaypointSearch> search_;  ///< none for a standing path
};

}  // namespace kleg
