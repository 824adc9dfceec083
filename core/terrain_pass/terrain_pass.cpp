#include "kleg/core/terrain_pass/terrain_pass.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "kleg/core/input/error.h"
#include "kleg/core/scenario/gap_check.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/stones_terrain.h"
#include "kleg/core/terrain_pass/body_path_planner.h"
#include "kleg/core/terrain_pass/contact_timing.h"
#include "kleg/core/terrain_pass/foothold_snapping.h"
#include "kleg/core/terrain_pass/ground_cells.h"
#include "kleg/core/terrain_pass/pass_text.h"
#include "kleg/core/terrain_pass/planner_catalogue.h"
#include "kleg/core/terrain_pass/stone_choice.h"
#include "kleg/core/terrain_pass/timing_search.h"
#include "kleg/core/terrain_pass/traversability.h"

namespace kleg {
namespace {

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

/// A box laid along the walk from start to goal (along x when they
/// coincide): the segment, the no-go regions, planner.area_margin around
/// them, at most planner.max_detour beyond the segment on any side. The CoM
/// stays in it; the ground cells extend another body box radius.
OrientedBox planningArea(const Scenario& scenario) {
  const PlannerSettings& settings = scenario.planner;
  const Eigen::Vector2d start = scenario.task.start, goal = scenario.task.goal;
  const double length = (goal - start).stableNorm();  // no overflow for far goals
  OrientedBox area;
  area.origin = start;
  if (length > 0.0) area.axis = (goal - start) / length;
  area.lower = Eigen::Vector2d::Zero();
  area.upper = Eigen::Vector2d(length, 0.0);
  const Eigen::Vector2d limit_lower = area.lower - Eigen::Vector2d::Constant(settings.max_detour);
  const Eigen::Vector2d limit_upper = area.upper + Eigen::Vector2d::Constant(settings.max_detour);
  for (const NoGoRegion& region : scenario.environment.no_go) {
    const GroundBox extent = localExtent(region, area);
    area.lower = area.lower.cwiseMin(extent.lower);
    area.upper = area.upper.cwiseMax(extent.upper);
  }
  area.lower = (area.lower - Eigen::Vector2d::Constant(settings.area_margin)).cwiseMax(limit_lower);
  area.upper = (area.upper + Eigen::Vector2d::Constant(settings.area_margin)).cwiseMin(limit_upper);
  return area;
}

/// The pass: the area and its ground cells, the traversability test, the
/// body path, the footholds, and the boxes and discs the assembler makes
/// blocks of.
class TerrainPass {
 public:
  explicit TerrainPass(const Scenario& scenario);
  Seed run(const ContactSchedule& schedule);

 private:
  void checkEnd(const Eigen::Vector2d& p, double yaw, const char* which);
  InputError noPath(const ContactSchedule& schedule) const;
  InputError noTiming(const ContactSchedule& schedule, const TimedPath& path) const;
  /// The straight line from start to goal, timed as a planned path is.
  std::shared_ptr<const TimedPath> straightLine() const;
  void checkTurnInPlace(const TimedPath& path, int intervals) const;
  InputError error(const std::string& key, const std::string& message) const {
    return InputError(scenario_.where(key), key, message);
  }

  const Scenario& scenario_;
  OrientedBox bounds_;  ///< where the CoM may go
  std::shared_ptr<const GroundCells> cells_;
  std::unique_ptr<Traversability> traversability_;
};

TerrainPass::TerrainPass(const Scenario& scenario) : scenario_(scenario) {
  if (!isTerrainPassPlanner(scenario.planner.planner)) {
    std::string known;
    for (const std::string& name : terrainPassPlanners()) known += (known.empty() ? "" : ", ") + name;
    throw error("planner.planner", "unknown planner '" + scenario.planner.planner + "' (known: " + known + ")");
  }
  bounds_ = planningArea(scenario);
  // The cells cover every point of the body box at any CoM inside the bounds.
  const OrientedBox ground = bounds_.grown(reachRadius(scenario.robot) + 2.0 * kCellSize);
  // The cells are classified up front: refuse an area that would take
  // minutes to classify (or overflow the grid) before building it.
  const double count = GroundCells::countFor(ground), limit = scenario.planner.max_ground_cells;
  if (!(count <= limit))
    throw error("task.goal", "the planning area is too large for the terrain pass: " +
                                 (std::isfinite(count) ? shortNumber(count) : std::string("too many")) +
                                 " ground cells of " + shortNumber(kCellSize) +
                                 " m, more than planner.max_ground_cells " + shortNumber(limit));
  cells_ = std::make_shared<GroundCells>(*scenario.environment.terrain, scenario.environment.no_go, ground,
                                         footholdLimits(scenario));
  traversability_ =
      std::make_unique<Traversability>(scenario.robot, scenario.planner, scenario.environment.no_go, cells_);
}

/// The robot stands at the start and the goal with its feet at their nominal
/// places: there the trunk must stay out of the regions, and the walk may
/// leave or reach an end whose reach box meets one.
void TerrainPass::checkEnd(const Eigen::Vector2d& p, double yaw, const char* which) {
  if (traversability_->check(p.x(), p.y(), yaw).ok()) return;
  const PoseCheck check = traversability_->checkEnd(p.x(), p.y(), yaw);
  if (!check.ok())
    throw error(std::string("task.") + which, std::string("no path from start to goal: at the ") + which + ", " +
                                                  traversability_->describe(check, p, yaw));
  traversability_->relaxNear(p.x(), p.y(), yaw);
}

std::shared_ptr<const TimedPath> TerrainPass::straightLine() const {
  const Traversability& traversability = *traversability_;
  const double nominal_height = scenario_.robot.nominal_height;
  return std::make_shared<TimedPath>(
      std::vector<Eigen::Vector2d>{scenario_.task.start, scenario_.task.goal}, scenario_.gait.duration(),
      scenario_.task.start_yaw, scenario_.task.yaw,
      [&](double x, double y, double psi) { return traversability.meanFootHeight(x, y, psi) + nominal_height; });
}

/// The planner found nothing: say so, and name the limit that refuses the
/// straight line, and where.
InputError TerrainPass::noPath(const ContactSchedule& schedule) const {
  const PlannerSettings& settings = scenario_.planner;
  std::string message = "no path from start to goal: " + settings.planner + " found none within " +
                        shortNumber(settings.time_limit) + " s (planner.time_limit)";
  const std::optional<RefusedPose> refused =
      traversability_->worstRefused(scenario_.task.start, scenario_.task.goal, scenario_.task.start_yaw,
                                    scenario_.task.yaw);
  if (!refused) return error("planner", message + ", though the straight line is clear");
  message += "; on the straight line, " + traversability_->describe(refused->check, refused->where, refused->yaw);
  if (refused->check.problem == PoseProblem::no_foothold) {
    // Which contact of that leg lands the gait on the refused ground, and
    // what it would take to pass over it: the straight line timed as the
    // reference would be.
    const TimedPath line = *straightLine();
    if (const std::optional<std::string> missing = missingFoothold(scenario_, schedule, line, *cells_))
      message += "; timed as the gait walks it, " + *missing;
  }
  if (refused->check.problem == PoseProblem::no_go)
    message += ", and a way around keeps within planner.area_margin " + shortNumber(settings.area_margin) +
               " m of the regions and planner.max_detour " + shortNumber(settings.max_detour) + " m of the line";
  return error("planner", message);
}

/// No timing along the path gives every contact run ground in reach: say
/// which bounds the search kept to, and which run the minimum-jerk timing
/// leaves without ground and what would cross there.
InputError TerrainPass::noTiming(const ContactSchedule& schedule, const TimedPath& path) const {
  const double a_max = scenario_.environment.friction * scenario_.environment.gravity;
  const double T = schedule.intervalCount() * scenario_.gait.dt;
  const double fastest = std::min(kSpeedFactor * path.length() / T, std::sqrt(a_max * path.length()));
  std::string message = "no timing of the body along its path of " + shortNumber(path.length()) +
                        " m (at rest at both ends, |s̈| ≤ μ g0 = " + shortNumber(a_max) + " m/s², at most " +
                        shortNumber(fastest) + " m/s) gives every contact run ground in reach at each of its knots";
  if (const std::optional<GapVerdict> gap = gapVerdict(scenario_, schedule, fastest)) return error("environment.terrain", gap->message);
  if (const std::optional<std::string> missing = missingFoothold(scenario_, schedule, path, *cells_))
    message += "; timed with minimum jerk, " + *missing;
  return error("environment", message);
}

/// A walk is checked by the planner, at the headings of its states from
/// task.start_yaw to task.yaw; a turn on the spot is planned by no one, so
/// its poses at the knots, the ones the reach boxes are built at, are checked
/// here (the start and the goal pose were, by checkEnd).
void TerrainPass::checkTurnInPlace(const TimedPath& path, int intervals) const {
  if (path.length() > 0.0 || scenario_.task.start_yaw == scenario_.task.yaw) return;
  for (int i = 1; i < intervals; ++i) {
    const double t = i * scenario_.gait.dt;
    const Eigen::Vector2d p = path.position(t).head<2>();
    const PoseCheck check = traversability_->check(p.x(), p.y(), path.yaw(t));
    if (!check.ok())
      throw error("task.start_yaw", "the body cannot turn on the spot from task.start_yaw to task.yaw: " +
                                        traversability_->describe(check, p, path.yaw(t)) + ", heading " +
                                        shortNumber(path.yaw(t)) + " rad");
  }
}

Seed TerrainPass::run(const ContactSchedule& schedule) {
  const Scenario& s = scenario_;
  checkEnd(s.task.start, s.task.start_yaw, "start");
  checkEnd(s.task.goal, s.task.yaw, "goal");

  // Every leg finds ground at every pose of the path when it can. Where some
  // pose of the straight line leaves a foot without ground, a foot the gait
  // has in the air may pass over ground it cannot stand on: a straight line
  // that passes so is the path (the swing feet cross the gap along the
  // walk); else the planner looks for a path with ground for every leg, and
  // when there is none, for one with ground for the legs down.
  std::shared_ptr<const TimedPath> path;
  BodyPathSource source = BodyPathSource::planner;
  const auto lineRefused = [&] {
    return traversability_->worstRefused(s.task.start, s.task.goal, s.task.start_yaw, s.task.yaw).has_value();
  };
  const bool walk = (s.task.goal - s.task.start).norm() >= kPointPathLength;
  const auto timing = walk ? std::make_shared<ContactTiming>(schedule, s.task.start, s.task.goal) : nullptr;
  if (walk && lineRefused()) {
    traversability_->useContactTiming(timing);
    if (!lineRefused()) path = straightLine(), source = BodyPathSource::straight_line;
    traversability_->useContactTiming(nullptr);
  }
  if (!path) path = BodyPathPlanner(s, bounds_, *traversability_).plan();
  if (!path && walk) {
    traversability_->useContactTiming(timing);
    path = BodyPathPlanner(s, bounds_, *traversability_).plan();
    source = BodyPathSource::planner_legs_down;
  }
  if (!walk) source = BodyPathSource::in_place;
  if (!path) throw noPath(schedule);
  // The timing along the path that gives every contact run ground in reach.
  bool retimed = false;
  if (walk) {
    const std::optional<BodyTiming> timing = chooseTiming(s, schedule, *path, *cells_);
    if (!timing) throw noTiming(schedule, *path);
    if ((retimed = !timing->isMinimumJerk())) path = std::make_shared<TimedPath>(*path, *timing);
  }

  Seed seed;
  checkTurnInPlace(*path, schedule.intervalCount());
  seed.path = path;
  TerrainPassSummary summary;
  summary.planner = s.planner.planner;
  summary.source = source;
  summary.path_length = path->length();
  summary.retimed = retimed;
  if (retimed) summary.fastest = path->timing().fastest();

  // Stepping stones: each contact run stands on a stone the search chose
  // and keeps its margin inside it.
  if (const auto* stones = dynamic_cast<const StonesTerrain*>(s.environment.terrain.get())) {
    summary.on_stones = true;
    for (const ChosenStone& chosen : chooseStones(s, schedule, *path, *stones)) {
      seed.footholds.emplace_back(chosen.position);
      seed.stones.emplace_back(stones->stones()[static_cast<std::size_t>(chosen.stone)]);
      ++summary.footholds;
      if (chosen.moved > 0.0) ++summary.moved;
      summary.largest_move = std::max(summary.largest_move, chosen.moved);
    }
  }
  // Bad ground to keep the feet off: each foothold stays in its box.
  const bool keep_off_bad_ground = cells_->anyFootholdRefused();
  for (const SnappedFoothold& foothold :
       seed.stones.empty() ? snapFootholds(s, schedule, *path, *cells_) : std::vector<SnappedFoothold>{}) {
    seed.footholds.emplace_back(foothold.position);
    seed.foothold_regions.push_back(keep_off_bad_ground ? std::optional<GroundBox>(foothold.region) : std::nullopt);
    ++summary.footholds;
    if (foothold.moved > 0.0) ++summary.moved;
    summary.largest_move = std::max(summary.largest_move, foothold.moved);
    if (!foothold.left_to_timing.empty() && summary.left_to_timing++ == 0)
      summary.first_left_to_timing = foothold.left_to_timing;
  }
  seed.terrain_pass = summary;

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

Seed terrainPassSeed(const Scenario& scenario, const ContactSchedule& schedule) {
  const auto start = std::chrono::steady_clock::now();
  TerrainPass pass(scenario);
  Seed seed = pass.run(schedule);
  seed.terrain_pass->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return seed;
}

}  // namespace kleg
