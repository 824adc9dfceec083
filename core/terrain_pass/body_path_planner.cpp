#include "kleg/core/terrain_pass/body_path_planner.h"

#include <vector>

#include "kleg/core/scenario/scenario.h"

namespace kleg {
namespace {

bool moves(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  return (goal - start).norm() >= kPointPathLength;
}

}  // namespace

BodyPathPlanner::BodyPathPlanner(const Scenario& scenario, const OrientedBox& area,
                                 const Traversability& traversability)
    : scenario_(scenario), traversability_(traversability) {
  if (moves(scenario.task.start, scenario.task.goal)) search_ = makeWaypointSearch(scenario, area, traversability);
}

BodyPathPlanner::~BodyPathPlanner() = default;

std::shared_ptr<const TimedPath> BodyPathPlanner::plan() {
  const Scenario& s = scenario_;
  std::vector<Eigen::Vector2d> waypoints{s.task.start};
  if (search_) {
    auto found = search_->solve();
    if (!found) return nullptr;
    waypoints = std::move(*found);
  }
  const Traversability& traversability = traversability_;
  const double nominal_height = s.robot.nominal_height;
  return std::make_shared<TimedPath>(
      waypoints, s.gait.duration(), s.task.start_yaw, s.task.yaw,
      [&](double x, double y, double psi) { return traversability.meanFootHeight(x, y, psi) + nominal_height; });
}

}  // namespace kleg
