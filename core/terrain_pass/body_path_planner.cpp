#include "kleg/core/terrain_pass/body_path_planner.h"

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
#include "kleg/core/terrain_pass/planner_catalogue.h"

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

bool moves(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  return (goal - start).norm() >= kPointPathLength;
}

}  // namespace

struct BodyPathPlanner::Ompl {
  std::lock_guard<std::mutex> lock{omplMutex()};
  LogLevelScope warnings_only{ompl::msg::LOG_WARN};
  std::unique_ptr<og::SimpleSetup> setup;
  ob::PlannerPtr planner;
};

BodyPathPlanner::BodyPathPlanner(const Scenario& scenario, const OrientedBox& area,
                                 const Traversability& traversability)
    : scenario_(scenario), traversability_(traversability) {
  const Eigen::Vector2d start = scenario.task.start, goal = scenario.task.goal;
  if (!moves(start, goal)) return;
  const PlannerSettings& settings = scenario.planner;
  ompl_ = std::make_unique<Ompl>();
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

  ompl_->setup = std::make_unique<og::SimpleSetup>(space);
  og::SimpleSetup& setup = *ompl_->setup;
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
  ompl_->planner = makePlanner(settings.planner, si);
  if (!ompl_->planner) throw std::logic_error("no terrain-pass planner '" + settings.planner + "'");
  setup.setPlanner(ompl_->planner);
  setup.setup();
}

BodyPathPlanner::~BodyPathPlanner() = default;

std::shared_ptr<const TimedPath> BodyPathPlanner::plan() {
  const Scenario& s = scenario_;
  std::vector<Eigen::Vector2d> waypoints{s.task.start};
  if (ompl_) {
    og::SimpleSetup& setup = *ompl_->setup;
    ob::PlannerTerminationCondition stop = ob::timedPlannerTerminationCondition(s.planner.time_limit);
    if (ompl_->planner->getSpecs().optimizingPaths) {
      // Atomic: PRMstar asks from its two threads at once.
      auto calls = std::make_shared<std::atomic<unsigned>>(0);
      stop = ob::plannerOrTerminationCondition(
          stop, ob::PlannerTerminationCondition([calls] { return ++*calls > kOptimizingIterations; }));
    }
    setup.solve(stop);
    if (!setup.haveExactSolutionPath()) return nullptr;

    og::PathGeometric path = setup.getSolutionPath();
    // A straight segment stays as it is; anything else is shortened and smoothed.
    if (path.getStateCount() > 2) {
      setup.getPathSimplifier()->simplifyMax(path);
      setup.getPathSimplifier()->smoothBSpline(path, kSmoothingSteps);
    }
    waypoints.clear();
    for (std::size_t k = 0; k < path.getStateCount(); ++k) {
      const auto* pose = path.getState(static_cast<unsigned>(k))->as<ob::SE2StateSpace::StateType>();
      waypoints.emplace_back(pose->getX(), pose->getY());
    }
  }
  const Traversability& traversability = traversability_;
  const double nominal_height = s.robot.nominal_height;
  return std::make_shared<TimedPath>(
      waypoints, s.gait.duration(), s.task.start_yaw, s.task.yaw,
      [&](double x, double y, double psi) { return traversability.meanFootHeight(x, y, psi) + nominal_height; });
}

}  // namespace kleg
