/// OMPL's search of the body's waypoints (waypoint_search.h): a SimpleSetup
/// over SE(2) whose validity checker asks Traversability. This library,
/// libkleg_ompl, is the one owner of OMPL in kleg (STYLE 11).

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/ground_cells.h"
#include "kleg/core/terrain_pass/ompl/planner_factories.h"
#include "kleg/core/terrain_pass/planner_catalogue.h"
#include "kleg/core/terrain_pass/waypoint_search.h"

namespace kleg {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// B-spline smoothing steps after simplification (PathSimplifier::smoothBSpline).
constexpr unsigned kSmoothingSteps = 5;

std::mutex& omplMutex() {
  static std::mutex mutex;
  return mutex;
}

/// Sets OMPL's log level for a scope and restores it afterwards.
class LogLevelScope {
 public:
  explicit LogLevelScope(ompl::msg::LogLevel level) : previous_(ompl::msg::getLogLevel()) {
    ompl::msg::setLogLevel(level);
  }
  ~LogLevelScope() { ompl::msg::setLogLevel(previous_); }
  LogLevelScope(const LogLevelScope&) = delete;
  LogLevelScope& operator=(const LogLevelScope&) = delete;

 private:
  ompl::msg::LogLevel previous_;
};

/// OMPL asks this whether an SE(2) state (x, y, ψ) of the CoM is in the
/// planning area and traversable.
class TraversabilityChecker : public ob::StateValidityChecker {
 public:
  TraversabilityChecker(const ob::SpaceInformationPtr& si, const OrientedBox& area,
                        const Traversability& traversability)
      : ob::StateValidityChecker(si), area_(area), traversability_(traversability) {}

  bool isValid(const ob::State* state) const override {
    const auto* pose = state->as<ob::SE2StateSpace::StateType>();
    return area_.contains({pose->getX(), pose->getY()}) &&
           traversability_.check(pose->getX(), pose->getY(), pose->getYaw()).ok();
  }

 private:
  const OrientedBox& area_;
  const Traversability& traversability_;
};

/// OMPL's seed generator and log level are process-wide: a search holds the
/// lock on them from construction to destruction, so one plans at a time.
class OmplWaypointSearch : public WaypointSearch {
 public:
  OmplWaypointSearch(const Scenario& scenario, const OrientedBox& area, const Traversability& traversability);
  std::optional<std::vector<Eigen::Vector2d>> solve() override;

 private:
  std::lock_guard<std::mutex> lock_{omplMutex()};
  LogLevelScope warnings_only_{ompl::msg::LOG_WARN};
  const Scenario& scenario_;
  std::unique_ptr<og::SimpleSetup> setup_;
  ob::PlannerPtr planner_;
};

OmplWaypointSearch::OmplWaypointSearch(const Scenario& scenario, const OrientedBox& area,
                                       const Traversability& traversability)
    : scenario_(scenario) {
  const Eigen::Vector2d start = scenario.task.start, goal = scenario.task.goal;
  const PlannerSettings& settings = scenario.planner;
  // Every OMPL generator made from here on takes its seed from this one (0 is
  // not a seed OMPL accepts; it acts as 1).
  {
    LogLevelScope quiet(ompl::msg::LOG_NONE);  // re-seeding after the first pass is reported as an error
    ompl::RNG::setSeed(settings.seed == 0 ? 1u : settings.seed);
  }

  auto space = std::make_shared<ob::SE2StateSpace>();
  // OMPL samples the world-axis box around the area; the checker keeps the
  // states inside it.
  const GroundBox box = area.bounds();
  ob::RealVectorBounds bounds(2);
  for (int a = 0; a < 2; ++a) {
    bounds.setLow(static_cast<unsigned>(a), box.lower[a]);
    bounds.setHigh(static_cast<unsigned>(a), box.upper[a]);
  }
  space->setBounds(bounds);

  setup_ = std::make_unique<og::SimpleSetup>(space);
  og::SimpleSetup& setup = *setup_;
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  setup.setStateValidityChecker(std::make_shared<TraversabilityChecker>(si, area, traversability));
  // Motions are checked every cell length (the SE(2) metric adds ½|Δψ|).
  si->setStateValidityCheckingResolution(kCellSize / space->getMaximumExtent());

  // The body leaves facing ψ_start and arrives facing ψ_goal.
  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  from->setXY(start.x(), start.y());
  from->setYaw(scenario.task.start_yaw);
  to->setXY(goal.x(), goal.y());
  to->setYaw(scenario.task.yaw);
  // OMPL's SO(2) bounds are [−π, π): a heading of π (a walk along −x) it wants
  // as −π, and any other turn brought into that range.
  from.enforceBounds();
  to.enforceBounds();
  setup.setStartAndGoalStates(from, to);
  setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  planner_ = makePlanner(settings.planner, si);
  if (!planner_) throw std::logic_error("no terrain-pass planner '" + settings.planner + "'");
  setup.setPlanner(planner_);
  setup.setup();
}

std::optional<std::vector<Eigen::Vector2d>> OmplWaypointSearch::solve() {
  og::SimpleSetup& setup = *setup_;
  ob::PlannerTerminationCondition stop = ob::timedPlannerTerminationCondition(scenario_.planner.time_limit);
  if (planner_->getSpecs().optimizingPaths) {
    // Atomic: PRMstar asks from its two threads at once.
    auto calls = std::make_shared<std::atomic<unsigned>>(0);
    stop = ob::plannerOrTerminationCondition(
        stop, ob::PlannerTerminationCondition([calls] { return ++*calls > kOptimizingIterations; }));
  }
  setup.solve(stop);
  if (!setup.haveExactSolutionPath()) return std::nullopt;

  og::PathGeometric path = setup.getSolutionPath();
  // A straight segment stays as it is; anything else is shortened and smoothed.
  if (path.getStateCount() > 2) {
    setup.getPathSimplifier()->simplifyMax(path);
    setup.getPathSimplifier()->smoothBSpline(path, kSmoothingSteps);
  }
  std::vector<Eigen::Vector2d> waypoints;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const auto* pose = path.getState(static_cast<unsigned>(k))->as<ob::SE2StateSpace::StateType>();
    waypoints.emplace_back(pose->getX(), pose->getY());
  }
  return waypoints;
}

}  // namespace

}  // namespace kleg

extern "C" kleg::WaypointSearch* kleg_make_waypoint_search(const kleg::Scenario& scenario,
                                                           const kleg::OrientedBox& area,
                                                           const kleg::Traversability& traversability) {
  return new kleg::OmplWaypointSearch(scenario, area, traversability);
}
