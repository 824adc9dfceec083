#include "kleg/core/terrain_pass/terrain_pass.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "kleg/core/problem/contact_schedule.h"
#include "kleg/core/problem/nominal_foothold.h"
#include "kleg/core/problem/rotation.h"
#include "kleg/core/scenario/error.h"
#include "kleg/core/terrain_pass/ground_cells.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/timed_path.h"
#include "kleg/core/terrain_pass/traversability.h"

namespace kleg {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// The planning area extends this far beyond start, goal and the no-go
/// regions, for the CoM [m]; the cells extend another body box radius.
constexpr double kAreaMargin = 0.5;
/// The area never extends further than this beyond start and goal [m], so
/// that a region far away does not grow the cell grid.
constexpr double kMaxDetour = 2.0;
/// B-spline smoothing steps after simplification (PathSimplifier::smoothBSpline).
constexpr unsigned kSmoothingSteps = 5;
/// At most this many 2.5 cm ground cells (156 m² of the band along the walk,
/// legs' reach included: about 65 m of open walk in any direction):
/// classifying them is the pass's fixed cost, up to about half a second on
/// rough ground.
constexpr double kMaxGroundCells = 2.5e5;

using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
std::pair<std::string, PlannerFactory> entry(const char* name) {
  return {name, [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); }};
}

/// BIT* and ABIT* search k nearest neighbours by default, a variant OMPL wants
/// named with a leading k (it renames it with a warning otherwise).
template <class P>
std::pair<std::string, PlannerFactory> kNearestEntry(const char* name, const char* ompl_name) {
  const std::string own(ompl_name);
  return {name, [own](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si, own); }};
}

const std::vector<std::pair<std::string, PlannerFactory>>& planners() {
  static const std::vector<std::pair<std::string, PlannerFactory>> list = {
      entry<og::RRTConnect>("RRTConnect"), entry<og::RRT>("RRT"),
      entry<og::RRTstar>("RRTstar"),       entry<og::InformedRRTstar>("InformedRRTstar"),
      entry<og::RRTsharp>("RRTsharp"),     entry<og::BiTRRT>("BiTRRT"),
      entry<og::TRRT>("TRRT"),             entry<og::LazyRRT>("LazyRRT"),
      entry<og::PRM>("PRM"),               entry<og::PRMstar>("PRMstar"),
      entry<og::LazyPRM>("LazyPRM"),       entry<og::LazyPRMstar>("LazyPRMstar"),
      entry<og::KPIECE1>("KPIECE1"),       entry<og::BKPIECE1>("BKPIECE1"),
      entry<og::LBKPIECE1>("LBKPIECE1"),   entry<og::EST>("EST"),
      entry<og::BiEST>("BiEST"),           entry<og::SBL>("SBL"),
      kNearestEntry<og::BITstar>("BITstar", "kBITstar"), kNearestEntry<og::ABITstar>("ABITstar", "kABITstar"),
      entry<og::FMT>("FMT"),               entry<og::BFMT>("BFMT"),
  };
  return list;
}

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(3) << value;
  return out.str();
}

std::string point(const Eigen::Vector2d& p) { return "(" + number(p.x()) + ", " + number(p.y()) + ")"; }

/// OMPL's seed generator and log level are process-wide: one pass at a time.
std::mutex& passMutex() {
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

/// The extent of a region along the box's axis and normal, (s, t) [m].
GroundBox localExtent(const NoGoRegion& region, const OrientedBox& frame) {
  if (region.shape() == NoGoRegion::Shape::circle) {
    const Eigen::Vector2d c = frame.local(region.center());
    return {c - Eigen::Vector2d::Constant(region.radius()), c + Eigen::Vector2d::Constant(region.radius())};
  }
  GroundBox extent{frame.local(region.vertices().front()), frame.local(region.vertices().front())};
  for (const Eigen::Vector2d& v : region.vertices()) {
    extent.lower = extent.lower.cwiseMin(frame.local(v));
    extent.upper = extent.upper.cwiseMax(frame.local(v));
  }
  return extent;
}

/// The one owner of OMPL in kleg: it builds the SimpleSetup over SE(2), plans,
/// simplifies and hands the path on as a seed.
class TerrainPass {
 public:
  explicit TerrainPass(const Scenario& scenario);
  Seed run(const ContactSchedule& schedule);

 private:
  OrientedBox planningArea() const;
  void checkPose(const Eigen::Vector2d& p, double yaw, const char* which) const;
  std::vector<Eigen::Vector2d> planBodyPath(double yaw) const;
  InputError error(const std::string& key, const std::string& message) const {
    return InputError(scenario_.where(key), key, message);
  }

  const Scenario& scenario_;
  const Terrain& terrain_;
  PlannerFactory factory_;
  OrientedBox bounds_;  ///< where the CoM may go
  std::shared_ptr<const GroundCells> cells_;
  std::unique_ptr<Traversability> traversability_;
};

TerrainPass::TerrainPass(const Scenario& scenario)
    : scenario_(scenario), terrain_(*scenario.environment.terrain) {
  for (const auto& [name, factory] : planners())
    if (name == scenario.planner.planner) factory_ = factory;
  if (!factory_) {
    std::string known;
    for (const std::string& name : terrainPassPlanners()) known += (known.empty() ? "" : ", ") + name;
    throw error("planner.planner", "unknown planner '" + scenario.planner.planner + "' (known: " + known + ")");
  }
  bounds_ = planningArea();
  // The cells cover every point of the body box at any CoM inside the bounds:
  // no point of a leg's reach box is further from the CoM than |r_λ| + |b_λ|.
  double radius = 0.0;
  for (const Leg& leg : scenario.robot.legs)
    radius = std::max(radius, leg.nominal.head<2>().norm() + leg.range.head<2>().norm());
  const OrientedBox ground = bounds_.grown(radius + 2.0 * kCellSize);
  // The cells are classified up front: refuse an area that would take
  // minutes to classify (or overflow the grid) before building it.
  if (!(GroundCells::countFor(ground) <= kMaxGroundCells))
    throw error("task.goal", "the planning area is too large for the terrain pass (more than " +
                                 number(kMaxGroundCells) + " ground cells of " + number(kCellSize) + " m)");
  cells_ = std::make_shared<GroundCells>(terrain_, scenario.environment.no_go, ground);
  traversability_ = std::make_unique<Traversability>(scenario.robot, scenario.environment.no_go, cells_);
}

/// A box laid along the walk from start to goal (along x when they
/// coincide): the segment, the no-go regions, kAreaMargin around them, at
/// most kMaxDetour beyond the segment on any side.
OrientedBox TerrainPass::planningArea() const {
  const Eigen::Vector2d start = scenario_.task.start, goal = scenario_.task.goal;
  const double length = (goal - start).stableNorm();  // no overflow for far goals
  OrientedBox area;
  area.origin = start;
  if (length > 0.0) area.axis = (goal - start) / length;
  area.lower = Eigen::Vector2d::Zero();
  area.upper = Eigen::Vector2d(length, 0.0);
  const Eigen::Vector2d limit_lower = area.lower - Eigen::Vector2d::Constant(kMaxDetour);
  const Eigen::Vector2d limit_upper = area.upper + Eigen::Vector2d::Constant(kMaxDetour);
  for (const NoGoRegion& region : scenario_.environment.no_go) {
    const GroundBox extent = localExtent(region, area);
    area.lower = area.lower.cwiseMin(extent.lower);
    area.upper = area.upper.cwiseMax(extent.upper);
  }
  area.lower = (area.lower - Eigen::Vector2d::Constant(kAreaMargin)).cwiseMax(limit_lower);
  area.upper = (area.upper + Eigen::Vector2d::Constant(kAreaMargin)).cwiseMin(limit_upper);
  return area;
}

void TerrainPass::checkPose(const Eigen::Vector2d& p, double yaw, const char* which) const {
  const PoseCheck check = traversability_->check(p.x(), p.y(), yaw);
  if (!check.ok())
    throw error(std::string("task.") + which, std::string("no path from start to goal: at the ") + which + " " +
                                                  point(p) + " " + traversability_->describe(check));
}

std::vector<Eigen::Vector2d> TerrainPass::planBodyPath(double yaw) const {
  const PlannerSettings& settings = scenario_.planner;
  // Every OMPL generator made from here on takes its seed from this one (0 is
  // not a seed OMPL accepts; it acts as 1).
  {
    LogLevelScope quiet(ompl::msg::LOG_NONE);  // re-seeding after the first pass is reported as an error
    ompl::RNG::setSeed(settings.seed == 0 ? 1u : settings.seed);
  }

  auto space = std::make_shared<ob::SE2StateSpace>();
  // OMPL samples the world-axis box around the area; the checker keeps the
  // states inside it.
  const GroundBox box = bounds_.bounds();
  ob::RealVectorBounds bounds(2);
  for (int a = 0; a < 2; ++a) {
    bounds.setLow(static_cast<unsigned>(a), box.lower[a]);
    bounds.setHigh(static_cast<unsigned>(a), box.upper[a]);
  }
  space->setBounds(bounds);

  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  setup.setStateValidityChecker(std::make_shared<TraversabilityChecker>(si, bounds_, *traversability_));
  // Motions are checked every cell length (the SE(2) metric adds ½|Δψ|).
  si->setStateValidityCheckingResolution(kCellSize / space->getMaximumExtent());

  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(scenario_.task.start.x(), scenario_.task.start.y());
  start->setYaw(yaw);
  goal->setXY(scenario_.task.goal.x(), scenario_.task.goal.y());
  goal->setYaw(yaw);
  // A walk along −x has ψ = π, which OMPL's SO(2) bounds refuse; it wants −π.
  start.enforceBounds();
  goal.enforceBounds();
  setup.setStartAndGoalStates(start, goal);
  setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  const ob::PlannerPtr planner = factory_(si);
  setup.setPlanner(planner);
  setup.setup();

  ob::PlannerTerminationCondition stop = ob::timedPlannerTerminationCondition(settings.time_limit);
  if (planner->getSpecs().optimizingPaths) {
    // Atomic: PRMstar asks from its two threads at once.
    auto calls = std::make_shared<std::atomic<unsigned>>(0);
    stop = ob::plannerOrTerminationCondition(
        stop, ob::PlannerTerminationCondition([calls] { return ++*calls > kOptimizingIterations; }));
  }
  setup.solve(stop);
  if (!setup.haveExactSolutionPath())
    throw error("planner", "no path from start to goal: " + settings.planner + " found none within " +
                               number(settings.time_limit) +
                               " s (no-go regions, gaps or steep ground may wall the goal off)");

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

Seed TerrainPass::run(const ContactSchedule& schedule) {
  const Scenario& s = scenario_;
  const Eigen::Vector2d start = s.task.start, goal = s.task.goal;
  const bool moves = (goal - start).norm() >= kPointPathLength;
  const double yaw = moves ? std::atan2(goal.y() - start.y(), goal.x() - start.x()) : s.task.yaw;
  checkPose(start, yaw, "start");
  checkPose(goal, yaw, "goal");

  std::vector<Eigen::Vector2d> waypoints{start};
  if (moves) {
    LogLevelScope warnings_only(ompl::msg::LOG_WARN);
    waypoints = planBodyPath(yaw);
  }

  Seed seed;
  const double nominal_height = s.robot.nominal_height;
  const Traversability& traversability = *traversability_;
  const Terrain& terrain = terrain_;
  const auto path = std::make_shared<TimedPath>(
      waypoints, s.gait.duration(), s.task.yaw,
      [&](double x, double y, double psi) { return traversability.meanFootHeight(x, y, psi) + nominal_height; });
  seed.path = path;

  // Footholds: the nominal place at the middle of each contact run, moved to
  // the nearest foothold cell within the leg's reach.
  const bool keep_off_bad_ground = cells_->anyFootholdRefused();
  for (const ContactRun& run : schedule.runs()) {
    const Leg& leg = s.robot.legs[static_cast<std::size_t>(run.leg)];
    const double t_mid = run.middleTime(s.gait.dt);
    const double psi = path->yaw(t_mid);
    const Eigen::Vector2d target = nominalFoothold(*path, run, s.gait.dt, leg.nominal).head<2>();
    const std::optional<Eigen::Vector2d> snapped =
        cells_->nearestFoothold(target, target, psi, leg.range.head<2>());
    if (!snapped)
      throw error("environment", "no foothold within reach of leg " + leg.name + " at t = " + number(t_mid) +
                                     " s near " + point(target) +
                                     " (a gap, a no-go region or steep ground covers its whole range)");
    seed.footholds.emplace_back(Eigen::Vector3d(snapped->x(), snapped->y(), terrain.height(snapped->x(), snapped->y())));
    // Bad ground to keep the feet off: each foothold stays in its box.
    const Eigen::Vector2d reach = yawRotation(psi).topLeftCorner<2, 2>().cwiseAbs() * leg.range.head<2>();
    seed.foothold_regions.push_back(keep_off_bad_ground ? std::optional<GroundBox>(cells_->footholdBox(*snapped, reach))
                                                        : std::nullopt);
  }

  // No-go regions: the CoM stays in a disc around the reference at every knot,
  // half as wide as the reference is far from the nearest region.
  if (!s.environment.no_go.empty()) {
    for (int i = 0; i <= schedule.intervalCount(); ++i) {
      const Eigen::Vector2d p = path->position(i * s.gait.dt).head<2>();
      double nearest = kInfinity;
      for (const NoGoRegion& region : s.environment.no_go) nearest = std::min(nearest, region.distance(p.x(), p.y()));
      if (!(nearest > 0.0))
        throw std::logic_error("the reference path enters a no-go region at knot " + std::to_string(i));
      seed.corridor.push_back(CorridorDisc{p, 0.5 * nearest});
    }
  }
  return seed;
}

}  // namespace

std::vector<std::string> terrainPassPlanners() {
  std::vector<std::string> names;
  for (const auto& planner : planners()) names.push_back(planner.first);
  return names;
}

Seed terrainPassSeed(const Scenario& scenario, const ContactSchedule& schedule) {
  std::lock_guard<std::mutex> lock(passMutex());
  TerrainPass pass(scenario);
  return pass.run(schedule);
}

}  // namespace kleg
