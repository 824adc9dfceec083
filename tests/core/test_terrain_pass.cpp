/// The terrain pass and what it makes of the plan: feet off gaps and no-go
/// regions and on the surface, the body around the regions, the same seed the
/// same plan, blocked worlds and unknown planners refused, and flat open
/// ground left as the problem of docs/model.md.

#include <gtest/gtest.h>

#include <set>

#include "kleg/core/model/nominal_foothold.h"
#include "kleg/core/terrain_pass/timed_path.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

const std::string kGap = "{terrain: {type: gap, x: 0.25, width: 0.15}}";
/// A circle across the straight line and a wall below it, too close to pass
/// between and too long to go around: the body must pass above the circle.
const std::string kNoGo =
    "{no_go: [{circle: [0.75, -0.05, 0.15]}, {polygon: [[0.6, -2.6], [0.9, -2.6], [0.9, -0.85], [0.6, -0.85]]}]}";

TEST(TerrainPass, NoFootholdStandsInTheGapAndFeetLieOnTheSurface) {
  const Solved s = solve(passScenario(kGap, "[0.6, 0.0]", 2));
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const Terrain& terrain = *s.problem.scenario->environment.terrain;
  int beyond = 0;
  for (const PlannedFoothold& f : s.plan.footholds) {
    EXPECT_TRUE(terrain.footholdAllowed(f.position.x(), f.position.y())) << "leg " << f.leg << " at " << f.position.x();
    EXPECT_TRUE(terrain.footholdAllowed(f.desired.x(), f.desired.y()));
    EXPECT_LT(std::abs(f.position.z() - terrain.height(f.position.x(), f.position.y())), 1e-6);
    if (f.position.x() > 0.4) ++beyond;
  }
  EXPECT_GT(beyond, 0);  // the feet did cross
}

TEST(TerrainPass, ItsSummaryCountsTheFootholdsSnappingMovedAndHowFar) {
  const auto scenario = scenarioFrom(passScenario(kGap, "[0.6, 0.0]", 2));
  const ContactSchedule schedule = scheduleOf(*scenario);
  const Seed seed = terrainPassSeed(*scenario, schedule);
  ASSERT_TRUE(seed.terrain_pass);
  const TerrainPassSummary& pass = *seed.terrain_pass;
  EXPECT_EQ(pass.planner, "RRTConnect");
  EXPECT_DOUBLE_EQ(pass.path_length, dynamic_cast<const TimedPath&>(*seed.path).length());
  EXPECT_GE(pass.path_length, 0.6 - 1e-9);  // no shorter than the straight line
  EXPECT_GT(pass.seconds, 0.0);
  ASSERT_EQ(pass.footholds, static_cast<int>(schedule.runs().size()));
  int moved = 0;
  double largest = 0.0;
  for (std::size_t r = 0; r < schedule.runs().size(); ++r) {
    const ContactRun& run = schedule.runs()[r];
    const Eigen::Vector3d nominal = nominalFoothold(
        *seed.path, run, scenario->gait.dt, scenario->robot.legs[static_cast<std::size_t>(run.leg)].nominal);
    const double d = (seed.footholds[r]->head<2>() - nominal.head<2>()).norm();
    moved += d > 0.0;
    largest = std::max(largest, d);
  }
  EXPECT_GT(moved, 0);  // some nominal place falls in the gap
  EXPECT_EQ(pass.moved, moved);
  EXPECT_NEAR(pass.largest_move, largest, 1e-12);
  // The assembled problem keeps it; without the pass there is none.
  EXPECT_EQ(assemble(scenario).terrain_pass->moved, moved);
  EXPECT_FALSE(problemFrom(smallTrot()).terrain_pass);
}

TEST(TerrainPass, FeetOnAStepLieOnTheSurfaceAndOffTheEdge) {
  const Solved s = solve(passScenario("{terrain: {type: step, x: 0.3, height: 0.08}}", "[0.6, 0.0]", 2));
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const Terrain& terrain = *s.problem.scenario->environment.terrain;
  for (const PlannedFoothold& f : s.plan.footholds) {
    EXPECT_LT(std::abs(f.position.z() - terrain.height(f.position.x(), f.position.y())), 1e-6);
    EXPECT_LE(terrain.gradient(f.position.x(), f.position.y()).norm(), PlannerSettings{}.max_foothold_slope);
  }
}

class AroundNoGoRegions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { solved_ = new Solved(solve(passScenario(kNoGo, "[1.5, 0.0]", 7))); }
  static void TearDownTestSuite() { delete solved_; }
  static Solved* solved_;
};
Solved* AroundNoGoRegions::solved_ = nullptr;

TEST_F(AroundNoGoRegions, TheSolvedPlanConverges) {
  EXPECT_TRUE(solved_->result.converged()) << solved_->result.brief();
}

TEST_F(AroundNoGoRegions, NoFootholdStandsInARegion) {
  const Scenario& s = *solved_->problem.scenario;
  for (const PlannedFoothold& f : solved_->plan.footholds) {
    EXPECT_GT(nearestRegion(s, f.position), 0.0) << "leg " << f.leg << " from interval " << f.first_interval;
    EXPECT_GT(nearestRegion(s, f.desired), 0.0);
  }
}

TEST_F(AroundNoGoRegions, TheBodyPathNeverCrossesARegion) {
  const Scenario& s = *solved_->problem.scenario;
  const Seed seed = passSeed(s);
  const double T = s.gait.duration();
  for (int k = 0; k <= 400; ++k) EXPECT_GT(nearestRegion(s, seed.path->position(T * k / 400)), 0.0);
  for (const Eigen::Vector3d& c : solved_->plan.com) EXPECT_GT(nearestRegion(s, c), 0.0);
  // It went around: somewhere the body is well off the straight line.
  double widest = 0.0;
  for (const Eigen::Vector3d& c : solved_->plan.com) widest = std::max(widest, std::abs(c.y()));
  EXPECT_GT(widest, 0.3);
}

TEST_F(AroundNoGoRegions, TheFeetOnlyGetBoxesAndTheComACorridorWhenThereIsBadGround) {
  std::set<std::string> names;
  for (const auto& block : solved_->problem.problem.constraintBlocks()) names.insert(block->name());
  EXPECT_EQ(names.count("foothold regions"), 1u);
  EXPECT_EQ(names.count("com corridor"), 1u);
}

TEST_F(AroundNoGoRegions, TheSeedCarriesEveryBoxAndDiscTheBlocksAreMadeOf) {
  const Scenario& s = *solved_->problem.scenario;
  const ContactSchedule schedule = scheduleOf(s);
  const Seed seed = terrainPassSeed(s, schedule);
  ASSERT_EQ(seed.footholds.size(), schedule.runs().size());
  ASSERT_EQ(seed.foothold_regions.size(), schedule.runs().size());
  for (std::size_t r = 0; r < schedule.runs().size(); ++r) {
    ASSERT_TRUE(seed.footholds[r] && seed.foothold_regions[r]) << "run " << r;
    EXPECT_TRUE(seed.foothold_regions[r]->contains(seed.footholds[r]->head<2>())) << "run " << r;
  }
  ASSERT_EQ(seed.corridor.size(), static_cast<std::size_t>(s.gait.intervalCount() + 1));
  for (const auto& disc : seed.corridor) {
    ASSERT_TRUE(disc);
    EXPECT_GT(disc->radius, 0.0);
    EXPECT_LT(disc->radius, nearestRegion(s, {disc->center.x(), disc->center.y(), 0.0}));
  }
  // The assembler made one row pair per box and one row per disc, from that data.
  for (const auto& block : solved_->problem.problem.constraintBlocks()) {
    if (block->name() == "foothold regions") {
      EXPECT_EQ(block->rows(), 2 * static_cast<int>(schedule.runs().size()));
    }
    if (block->name() == "com corridor") {
      EXPECT_EQ(block->rows(), s.gait.intervalCount() + 1);
    }
  }
}

TEST(TerrainPass, OnFlatOpenGroundTheProblemIsSpecSectionOnes) {
  const std::string with_pass = passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2);
  const std::string without = passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2, "{enabled: false}");
  const PlanningProblem a = problemFrom(with_pass), b = problemFrom(without);
  ASSERT_EQ(a.problem.constraintBlocks().size(), b.problem.constraintBlocks().size());
  for (std::size_t k = 0; k < a.problem.constraintBlocks().size(); ++k)
    EXPECT_EQ(a.problem.constraintBlocks()[k]->name(), b.problem.constraintBlocks()[k]->name());
  EXPECT_EQ(a.problem.variableCount(), b.problem.variableCount());
  EXPECT_EQ(a.problem.constraintCount(), b.problem.constraintCount());
  // The open straight line is kept: the same reference as without the pass.
  for (std::size_t i = 0; i < a.reference.com.size(); ++i)
    EXPECT_LT((a.reference.com[i] - b.reference.com[i]).norm(), 1e-9) << "knot " << i;
}

TEST(TerrainPass, TheSameSeedGivesTheSamePlan) {
  const std::string yaml = passScenario(kNoGo, "[1.5, 0.0]", 7);
  const Solved first = solve(yaml), second = solve(yaml);
  ASSERT_EQ(first.result.x.size(), second.result.x.size());
  EXPECT_TRUE(first.result.x == second.result.x);
  EXPECT_EQ(first.result.iterations, second.result.iterations);
}

TEST(TerrainPass, TheSeedIsUsed) {
  // The circle leaves room on both sides; some seed goes the other way or
  // along a different path than seed 1.
  const std::string world = "{no_go: [{circle: [0.75, 0.0, 0.15]}]}";
  const auto reference = [&](int seed) {
    const std::string planner = "{enabled: true, planner: RRTConnect, time_limit: 2.0, seed: " + std::to_string(seed) + "}";
    const auto s = scenarioFrom(passScenario(world, "[1.5, 0.0]", 7, planner));
    return passSeed(*s).path->position(s->gait.duration() / 2);
  };
  const Eigen::Vector3d one = reference(1);
  EXPECT_EQ(one, reference(1));
  bool differs = false;
  for (int seed = 2; seed <= 6 && !differs; ++seed) differs = (reference(seed) - one).norm() > 1e-9;
  EXPECT_TRUE(differs);
}

TEST(TerrainPass, OtherPlannersFindARepeatablePath) {
  const std::string world = "{no_go: [{circle: [0.75, 0.0, 0.15]}]}";
  for (const char* name : {"RRTstar", "KPIECE1", "BITstar"}) {
    SCOPED_TRACE(name);
    // The optimizing planners stop at their iteration cap long before the time limit.
    const std::string planner = std::string("{enabled: true, planner: ") + name + ", time_limit: 20, seed: 4}";
    const auto s = scenarioFrom(passScenario(world, "[1.5, 0.0]", 7, planner));
    const Seed a = passSeed(*s), b = passSeed(*s);
    const double T = s->gait.duration();
    for (int k = 0; k <= 20; ++k) {
      EXPECT_EQ(a.path->position(T * k / 20), b.path->position(T * k / 20));
      EXPECT_GT(nearestRegion(*s, a.path->position(T * k / 20)), 0.0);
    }
  }
}

TEST(TerrainPass, WalksInEveryDirectionGoAroundTheRegionToTheGoal) {
  // Along −x the heading is π, the edge of OMPL's SO(2) range.
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(-1.5, 0.0), Eigen::Vector2d(0.0, 1.5),
                                     Eigen::Vector2d(1.06, -1.06), Eigen::Vector2d(-1.06, 1.06)}) {
    SCOPED_TRACE(goal.transpose());
    const Eigen::Vector2d middle = 0.5 * goal;
    const std::string world = "{no_go: [{circle: [" + std::to_string(middle.x()) + ", " +
                              std::to_string(middle.y()) + ", 0.15]}]}";
    const std::string target = "[" + std::to_string(goal.x()) + ", " + std::to_string(goal.y()) + "]";
    const auto s = scenarioFrom(passScenario(world, target, 7));
    const Seed seed = passSeed(*s);
    const double T = s->gait.duration();
    for (int k = 0; k <= 40; ++k) EXPECT_GT(nearestRegion(*s, seed.path->position(T * k / 40)), 0.0) << k;
    EXPECT_LT((seed.path->position(T).head<2>() - goal).norm(), 1e-9);
  }
}

TEST(TerrainPass, ADiagonalWalkNeedsNoMoreGroundThanTheSameWalkAlongX) {
  // 20 m either way; the world-axis box around the diagonal one would hold
  // 3.6e5 cells, over the limit, but the band along it holds about 7e4.
  for (const char* goal : {"[20.0, 0.0]", "[14.14, 14.14]"}) {
    SCOPED_TRACE(goal);
    const auto s = scenarioFrom(passScenario("{terrain: {type: flat}}", goal, 5));
    EXPECT_NO_THROW(passSeed(*s));
  }
  expectInputError(passScenario("{terrain: {type: flat}}", "[80.0, 0.0]", 5), "too large for the terrain pass");
}

TEST(TerrainPass, AGoalInsideANoGoRegionIsAnInputError) {
  expectInputError(passScenario("{no_go: [{circle: [1.5, 0.0, 0.2]}]}", "[1.5, 0.0]", 5),
                   "no path from start to goal: at the goal");
}

TEST(TerrainPass, AWalledOffGoalIsAnInputError) {
  const std::string wall = "{no_go: [{polygon: [[0.7, -3.0], [0.8, -3.0], [0.8, 3.0], [0.7, 3.0]]}]}";
  expectInputError(passScenario(wall, "[1.5, 0.0]", 5, "{enabled: true, planner: RRTConnect, time_limit: 0.1}"),
                   "no path from start to goal: RRTConnect found none within 0.1 s");
}

TEST(TerrainPass, AGapTooWideToStepOverIsAnInputError) {
  // The plain trot keeps a front foot down at every knot: refused before
  // the pass, with the widest gap it crosses (2 b_x + v_max Δt).
  expectInputError(passScenario("{terrain: {type: gap, x: 0.3, width: 1.3}}", "[2.2, 0.0]", 2,
                                "{enabled: true, time_limit: 0.1}"),
                   "environment.terrain: the gait cannot carry LF and RF over the gap from x = 0.3 to 1.6 m, 1.3 m "
                   "wide");
}

TEST(TerrainPass, AnEndWhoseReachBoxMeetsARegionPlansWhileTheTrunkAndNominalFeetAreClear) {
  // The quadruped's reach box is [-0.5, 0.5] × [-0.3, 0.3] about the CoM, its
  // trunk (the CoM and the nominal feet) [-0.35, 0.35] × [-0.2, 0.2]. Each
  // circle meets a hind or front leg's reach box at the start or the goal
  // (1, 0), and stays 0.1 m from the trunk there.
  for (const char* circle : {"[-0.45, 0.35, 0.08]", "[1.45, -0.35, 0.08]"}) {
    SCOPED_TRACE(circle);
    const Solved s = solve(passScenario(std::string("{no_go: [{circle: ") + circle + "}]}", "[1.0, 0.0]", 5));
    const NoGoRegion& region = s.problem.scenario->environment.no_go.front();
    const Eigen::Vector2d end = region.center().x() < 0.5 ? Eigen::Vector2d(0.0, 0.0) : Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d to_reach = (region.center() - end).cwiseAbs() - Eigen::Vector2d(0.5, 0.3);
    const Eigen::Vector2d to_trunk = (region.center() - end).cwiseAbs() - Eigen::Vector2d(0.35, 0.2);
    ASSERT_LT(to_reach.cwiseMax(0.0).norm(), region.radius());
    ASSERT_GT(to_trunk.cwiseMax(0.0).norm() - region.radius(), PlannerSettings{}.body_clearance);

    ASSERT_TRUE(s.result.converged()) << s.result.brief();
    for (const PlannedFoothold& f : s.plan.footholds) EXPECT_GT(nearestRegion(*s.problem.scenario, f.position), 0.0);
    for (const Eigen::Vector3d& c : s.plan.com) EXPECT_GT(nearestRegion(*s.problem.scenario, c), 0.0);
  }
  // A circle that reaches into the trunk at the start is still refused.
  expectInputError(passScenario("{no_go: [{circle: [-0.45, 0.35, 0.2]}]}", "[1.0, 0.0]", 5),
                   "at the start, the trunk (the CoM and the nominal feet) at (0.00, 0.00) lies in a no-go region: "
                   "the robot cannot stand there");
}

TEST(TerrainPass, AnEndIsRefusedOnlyWhereItsTrunkEntersARegionNotForTheClearance) {
  // The trunk's side is y = 0.2; a circle of radius 0.1 centred at y leaves
  // y − 0.3 between them at the start: 0.049 and 0.02, under the clearance
  // 0.05, and touching.
  for (const char* y : {"0.349", "0.32", "0.3"}) {
    SCOPED_TRACE(y);
    const std::string circle = std::string("{no_go: [{circle: [0.0, ") + y + ", 0.1]}]}";
    const Solved s = solve(passScenario(circle, "[1.0, 0.0]", 5));
    ASSERT_TRUE(s.result.converged()) << s.result.brief();
    for (const PlannedFoothold& f : s.plan.footholds) EXPECT_GT(nearestRegion(*s.problem.scenario, f.position), 0.0);
  }
  // Into the trunk by a millimetre: refused, the same at the goal.
  expectInputError(passScenario("{no_go: [{circle: [0.0, 0.299, 0.1]}]}", "[1.0, 0.0]", 5),
                   "at the start, the trunk (the CoM and the nominal feet) at (0.00, 0.00) lies in a no-go region");
  expectInputError(passScenario("{no_go: [{circle: [1.0, -0.299, 0.1]}]}", "[1.0, 0.0]", 5),
                   "at the goal, the trunk (the CoM and the nominal feet) at (1.00, 0.00) lies in a no-go region");
}

TEST(TerrainPass, AnUnknownPlannerIsAnInputErrorNamingTheKey) {
  expectInputError(passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2, "{enabled: true, planner: Dijkstra}"),
                   "planner.planner: unknown planner 'Dijkstra' (known: RRTConnect");
}

}  // namespace
}  // namespace kleg::test
