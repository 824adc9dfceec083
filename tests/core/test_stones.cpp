/// Stepping stones: the terrain (heights, edges, the loader's refusals), the
/// search that chooses a stone per contact run, and the plans that keep each
/// foot planner.stone_margin inside its stone.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "kleg/core/terrain/smooth_edge.h"
#include "kleg/core/terrain/stones_terrain.h"
#include "kleg/core/terrain/swing_terrain.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/core/terrain_pass/stone_choice.h"
#include "kleg/core/terrain_pass/timed_path.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

ConfigNode stonesNode(const std::string& stones, const std::string& more = "") {
  const ConfigNode root = ConfigNode::loadString(
      "environment:\n  terrain: {type: stones" + more + ", stones: " + stones + "}\n", "scenario.yaml");
  return root["environment"]["terrain"];
}

const StonesTerrain& asStones(const Terrain& terrain) { return dynamic_cast<const StonesTerrain&>(terrain); }

/// A square stone [x0, x0 + side]² at `height` and a disc of radius 0.1 at (1, 0).
std::unique_ptr<Terrain> squareAndDisc(double height = 0.1) {
  return makeTerrain(stonesNode("[{polygon: [[0, 0], [0.3, 0], [0.3, 0.3], [0, 0.3]], height: " +
                                std::to_string(height) + "}, {circle: [1.0, 0.0, 0.1], height: 0.05}]"));
}

TEST(StonesTerrain, IsEachStonesHeightOnItAndMinusTheDepthBetween) {
  const auto terrain = squareAndDisc();
  EXPECT_EQ(terrain->type(), "stones");
  EXPECT_DOUBLE_EQ(terrain->height(0.15, 0.15), 0.1);
  EXPECT_DOUBLE_EQ(terrain->height(1.0, 0.05), 0.05);
  EXPECT_DOUBLE_EQ(terrain->height(0.6, 0.0), -1.0);
  EXPECT_EQ(terrain->gradient(0.15, 0.15), Eigen::Vector2d::Zero());
  // Across an edge, over kEdgeSmoothingWidth, the height climbs from −1 to the top.
  const double w = kEdgeSmoothingWidth;
  EXPECT_DOUBLE_EQ(terrain->height(0.3 + 0.5 * w, 0.15), -1.0);
  EXPECT_DOUBLE_EQ(terrain->height(0.3 - 0.5 * w, 0.15), 0.1);
  EXPECT_NEAR(terrain->height(0.3, 0.15), -0.45, 1e-12);  // the middle of the step
  EXPECT_LT(terrain->gradient(0.3, 0.15).x(), -100.0);
  // A foot stands on a stone's flat top, inside the band of its edge, and nowhere else.
  EXPECT_TRUE(terrain->refusesFootholds());
  EXPECT_TRUE(terrain->footholdAllowed(0.3 - 0.5 * w, 0.15));
  EXPECT_FALSE(terrain->footholdAllowed(0.3 - 0.5 * w + 1e-6, 0.15));
  EXPECT_FALSE(terrain->footholdAllowed(0.3, 0.15));
  EXPECT_TRUE(terrain->footholdAllowed(1.0, -0.09));
  EXPECT_FALSE(terrain->footholdAllowed(0.6, 0.0));
  // The body reads the nearest stone's top between the stones.
  EXPECT_DOUBLE_EQ(terrain->standingHeight(0.5, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(terrain->standingHeight(0.8, 0.0), 0.05);
  EXPECT_DOUBLE_EQ(terrain->standingHeight(-3.0, -2.0), 0.1);
  EXPECT_DOUBLE_EQ(makeTerrain(stonesNode("[{circle: [0, 0, 0.2], height: 0}]", ", depth: 0.3"))->height(1, 1), -0.3);
}

TEST(StonesTerrain, TouchingStonesOfOneHeightJoinLevel) {
  // S(d) + S(−d) = 1: along the shared edge the two bands add to the top.
  const auto terrain = makeTerrain(stonesNode(
      "[{polygon: [[0, 0], [0.2, 0], [0.2, 0.2], [0, 0.2]], height: 0.1},"
      " {polygon: [[0.2, 0], [0.4, 0], [0.4, 0.2], [0.2, 0.2]], height: 0.1}]"));
  for (double x = 0.19; x <= 0.21; x += 0.0005) {
    EXPECT_NEAR(terrain->height(x, 0.1), 0.1, 1e-12) << x;
    EXPECT_NEAR(terrain->gradient(x, 0.1).norm(), 0.0, 1e-9) << x;
  }
}

TEST(StonesTerrain, FindsTheNearestStoneAmongAThousand) {
  // A 40 × 25 field of 4 cm discs 10 cm apart: the bucketed search gives what
  // a look at every stone gives.
  std::string list = "[";
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 25; ++j)
      list += (list.size() > 1 ? ", " : "") + std::string("{circle: [") + std::to_string(0.1 * i) + ", " +
              std::to_string(0.1 * j) + ", 0.02], height: " + std::to_string(0.001 * (i + j)) + "}";
  const auto terrain = makeTerrain(stonesNode(list + "]"));
  const StonesTerrain& stones = asStones(*terrain);
  ASSERT_EQ(stones.stones().size(), 1000u);
  std::mt19937 generator(3);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p(-1.0 + 6.0 * generator() / 4294967296.0, -1.0 + 4.5 * generator() / 4294967296.0);
    double nearest = kInfinity;
    for (const Stone& stone : stones.stones()) nearest = std::min(nearest, std::max(0.0, -stone.inside(p)));
    EXPECT_NEAR(stones.nearestStone(p).second, nearest, 1e-12) << p.transpose();
  }
}

TEST(StonesTerrain, RefusesBadStonesNamingTheKey) {
  const auto refused = [](const std::string& stones, const std::string& more = "") {
    try {
      makeTerrain(stonesNode(stones, more));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto expectRefused = [&](const std::string& stones, const std::string& key, const std::string& words) {
    const std::string message = refused(stones);
    EXPECT_NE(message.find("scenario.yaml:2: " + key), std::string::npos) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
  };
  expectRefused("[{polygon: [[0, 0], [1, 0]], height: 0}]", "environment.terrain.stones[0].polygon",
                "at least 3 vertices, not 2");
  expectRefused("[{polygon: [[0, 0], [0, 1], [1, 1], [1, 0]], height: 0}]", "environment.terrain.stones[0].polygon",
                "clockwise; list them counter-clockwise");
  expectRefused("[{polygon: [[0, 0], [1, 0], [0.3, 0.3], [0, 1]], height: 0}]",
                "environment.terrain.stones[0].polygon", "not convex");
  expectRefused("[{circle: [0, 0, 0.1], height: 0}, {circle: [1, 0, 0], height: 0}]",
                "environment.terrain.stones[1].circle", "radius must be positive");
  expectRefused("[{circle: [0, 0, 0.1], height: 0}, {circle: [1, 0, -0.2], height: 0}]",
                "environment.terrain.stones[1].circle", "radius must be positive");
  expectRefused("[{circle: [0, 0, 0.3], height: 0}, {polygon: [[0.2, 0], [1, 0], [1, 1]], height: 0}]",
                "environment.terrain.stones[1]", "overlaps stone 0");
  expectRefused("[{polygon: [[0, 0], [1, 0], [1, 1], [0, 1]], height: 0}, "
                "{polygon: [[0.9, 0.9], [2, 0.9], [2, 2]], height: 0.1}]",
                "environment.terrain.stones[1]", "overlaps stone 0");
  expectRefused("[{circle: [0, 0, 0.3], height: 0}, {circle: [0.5, 0, 0.3], height: 0}]",
                "environment.terrain.stones[1]", "overlaps stone 0");
  expectRefused("[{circle: [0, 0, 0.3], height: -1.5}]", "environment.terrain.stones[0].height", "−depth");
  expectRefused("[{circle: [0, 0, 0.3], polygon: [[0, 0], [1, 0], [1, 1]], height: 0}]",
                "environment.terrain.stones[0]", "exactly one of polygon");
  expectRefused("[{circle: [0, 0, 0.3]}]", "environment.terrain.stones[0].height", "missing");
  expectRefused("[]", "environment.terrain.stones", "non-empty list");
  // Stones that only touch, along an edge or at a point, are fine.
  EXPECT_EQ(refused("[{circle: [0, 0, 0.3], height: 0}, {circle: [0.6, 0, 0.3], height: 0},"
                    " {polygon: [[0.9, -0.3], [1.5, -0.3], [1.5, 0.3], [0.9, 0.3]], height: 0}]"),
            "accepted");
}

TEST(StonesTerrain, ASwingClearsTheGapBetweenStonesAtTheirEdges) {
  // The swing terrain bridges ground no foot may stand on at the height of
  // its edges: between a top at 0.1 and one at 0.04 a swing foot clears
  // what lies between those, never the depth 1 m below.
  const auto terrain = makeTerrain(stonesNode(
      "[{polygon: [[0, 0], [0.3, 0], [0.3, 0.3], [0, 0.3]], height: 0.1},"
      " {polygon: [[0.5, 0], [0.8, 0], [0.8, 0.3], [0.5, 0.3]], height: 0.04}]"));
  const SwingTerrain swing(*terrain, 0.0, Eigen::AlignedBox2d(Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.7, 0.2)));
  for (double x = 0.32; x <= 0.48; x += 0.02) {
    EXPECT_GE(swing.height(x, 0.15), 0.04 - 1e-9) << x;
    EXPECT_LE(swing.height(x, 0.15), 0.1 + 1e-9) << x;
  }
  EXPECT_GT(swing.height(0.34, 0.15), swing.height(0.46, 0.15));  // from the higher edge down to the lower
}

/// stones_trot.yaml with planner.stone_margin `margin`.
std::string trotWithMargin(const std::string& margin) {
  std::string text = exampleText("stones_trot.yaml");
  const std::string key = "stone_margin: 0.02";
  text.replace(text.find(key), key.size(), "stone_margin: " + margin);
  return text;
}

TEST(StonesTerrain, RefusesAMarginNegativeOrWiderThanAStoneAllows) {
  const std::string negative = refusalOf(trotWithMargin("-0.01"));
  EXPECT_NE(negative.find("test.yaml:42: planner.stone_margin"), std::string::npos) << negative;
  const std::string on_the_edge = refusalOf(trotWithMargin("0.001"));
  EXPECT_NE(on_the_edge.find("test.yaml:42: planner.stone_margin: must be at least 0.0025 m"), std::string::npos)
      << on_the_edge;
  // The zig-zag's circles have r = 0.12, its squares an inscribed radius of 0.11.
  EXPECT_EQ(refusalOf(trotWithMargin("0.105")), "");
  const std::string wide = refusalOf(trotWithMargin("0.115"));
  EXPECT_NE(wide.find("test.yaml:42: planner.stone_margin: 0.115 m leaves no room for a foothold on stone 1 "
                      "(environment.terrain.stones[1])"),
            std::string::npos)
      << wide;
}

TEST(StonesTerrain, NeedsTheTerrainPass) {
  std::string text = exampleText("stones_trot.yaml");
  const std::string on = "enabled: true";
  text.replace(text.find(on), on.size(), "enabled: false");
  EXPECT_NE(refusalOf(text).find("environment.terrain: stepping stones keep feet off the ground between them only "
                                 "through the terrain pass, which is off: set planner.enabled: true"),
            std::string::npos)
      << refusalOf(text);
}

TEST(StoneChoice, GivesEveryContactRunAStoneWithRoomInsideItsMargin) {
  for (const char* example : {"stones_trot.yaml", "stones_biped.yaml"}) {
    SCOPED_TRACE(example);
    const auto scenario = scenarioFrom(exampleText(example));
    const ContactSchedule schedule = scheduleOf(*scenario);
    const Seed seed = passSeed(*scenario);
    const StonesTerrain& terrain = asStones(*scenario->environment.terrain);
    const double margin = scenario->planner.stone_margin;
    ASSERT_EQ(seed.stones.size(), schedule.runs().size());
    std::set<int> used;
    for (std::size_t r = 0; r < seed.stones.size(); ++r) {
      ASSERT_TRUE(seed.stones[r] && seed.footholds[r]);
      EXPECT_FALSE(seed.foothold_regions.size() > r && seed.foothold_regions[r]);  // the stone is the region
      const Eigen::Vector2d p = seed.footholds[r]->head<2>();
      EXPECT_GE(seed.stones[r]->inside(p), margin - 1e-9) << "run " << r;
      EXPECT_DOUBLE_EQ(seed.footholds[r]->z(), seed.stones[r]->height);
      used.insert(terrain.stoneAt(p));
    }
    // The walk uses the zig-zag, not only the platforms.
    EXPECT_GE(used.size(), 6u);
    // The body's reference follows the stones' tops, never the depth between them.
    for (int i = 0; i <= schedule.intervalCount(); ++i) {
      const double z = seed.path->position(i * scenario->gait.dt).z() - scenario->robot.nominal_height;
      EXPECT_GE(z, -1e-9) << "knot " << i;
      EXPECT_LE(z, 0.05 + 1e-9) << "knot " << i;
    }
  }
}

TEST(StoneChoice, RefusesNamingTheFirstContactRunWithoutAStone) {
  // A lone leg standing still beside a disc of r = 0.1 m at y = 0.26: its
  // reach box (y up to 0.2) holds a strip of the disc, foothold cells for
  // the pass, but none of it 0.05 m inside the rim.
  const std::string yaml =
      "robot:\n  mass: 40.0\n  nominal_height: 0.8\n  legs:\n"
      "    - {name: L, nominal: [0.0, 0.1, -0.8], range: [0.25, 0.1, 0.1]}\n"
      "environment:\n  terrain:\n    type: stones\n    stones:\n"
      "      - {circle: [0.0, 0.26, 0.1], height: 0.0}\n"
      "task: {start: [0.0, 0.0], goal: [0.0, 0.0]}\n"
      "gait:\n  dt: 0.05\n  phases:\n    - {type: stance, duration: 0.4}\n"
      "planner: " + plannerWith("stone_margin: 0.05") + "\n";
  expectInputError(yaml, "environment.terrain: no stone for leg L, on the ground from t = 0 to 0.4 s: no stone leaves "
                         "room for a foothold planner.stone_margin 0.05 m inside its edge within the leg's reach box "
                         "at the middle of the run; the nearest, stone 0, lies 0.06 m from its nominal foothold "
                         "(0.00, 0.10)");
  // With the default margin of 0.02 m the strip has room.
  EXPECT_NO_THROW(problemFrom(yaml.substr(0, yaml.find("planner: ")) + "planner: " + kPlanner + "\n"));
}

TEST(StoneChoice, PrefersTheStoneNearestTheNominalFoothold) {
  // A lone stance on two stones, one under the nominal foothold and one 8 cm
  // aside, both in reach: the search takes the one under the foot.
  const std::string yaml =
      "robot:\n  mass: 40.0\n  nominal_height: 0.8\n  legs:\n"
      "    - {name: L, nominal: [0.0, 0.1, -0.8], range: [0.25, 0.1, 0.1]}\n"
      "environment:\n  terrain:\n    type: stones\n    stones:\n"
      "      - {circle: [0.0, 0.1, 0.05], height: 0.0}\n"
      "      - {circle: [0.0, 0.18, 0.03], height: 0.0}\n"
      "task: {start: [0.0, 0.0], goal: [0.0, 0.0]}\n"
      "gait:\n  dt: 0.05\n  phases:\n    - {type: stance, duration: 0.4}\n"
      "planner: " + kPlanner + "\n";
  const auto scenario = scenarioFrom(yaml);
  const Seed seed = passSeed(*scenario);
  ASSERT_EQ(seed.footholds.size(), 1u);
  EXPECT_NEAR((seed.footholds[0]->head<2>() - Eigen::Vector2d(0.0, 0.1)).norm(), 0.0, 1e-12);
  EXPECT_EQ(seed.stones[0]->radius, 0.05);
}

TEST(StoneChoice, TheBipedIsTimedToStepOnEveryStoneInTurn) {
  // Timed with minimum jerk the body is still near the start when the first
  // steps land and hurries over the middle: each foot would step twice on
  // the start platform and then over a stone, 0.5 m, its whole reach. The
  // searched timing lands every step at the middle of the next stone.
  const auto scenario = scenarioFrom(exampleText("stones_biped.yaml"));
  const ContactSchedule schedule = scheduleOf(*scenario);
  const Seed seed = passSeed(*scenario);
  const StonesTerrain& terrain = asStones(*scenario->environment.terrain);
  ASSERT_TRUE(seed.terrain_pass->retimed);
  EXPECT_EQ(seed.terrain_pass->moved, 0);
  const std::vector<ContactRun>& runs = schedule.runs();
  std::vector<std::vector<int>> stones_of(2);  // each leg's stones in time order
  for (std::size_t r = 0; r < runs.size(); ++r) stones_of[static_cast<std::size_t>(runs[r].leg)].push_back(
      terrain.stoneAt(seed.footholds[r]->head<2>()));
  // Stones 1, 3, 5 lie under the left foot, 2, 4, 6 under the right; 0 and 7 are the platforms.
  EXPECT_EQ(stones_of[0], (std::vector<int>{0, 1, 3, 5, 7}));
  EXPECT_EQ(stones_of[1], (std::vector<int>{0, 2, 4, 6, 7}));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Stone& stone = *seed.stones[r];
    if (stone.shape == Stone::Shape::circle) {
      EXPECT_LT((seed.footholds[r]->head<2>() - stone.center).norm(), 0.01) << "run " << r;
    }
  }
  // At rest at both ends, |s̈| ≤ μ g0.
  const auto& path = dynamic_cast<const TimedPath&>(*seed.path);
  const double T = scenario->gait.duration();
  EXPECT_NEAR(path.timing().rate(0.0), 0.0, 1e-12);
  EXPECT_NEAR(path.timing().rate(T), 0.0, 1e-9);
  EXPECT_LE(path.timing().largestAcceleration(), scenario->environment.friction * scenario->environment.gravity + 1e-9);
}

TEST(StonePlans, KeepEveryFootholdInsideItsStoneByTheMargin) {
  for (const char* example : {"stones_trot.yaml", "stones_biped.yaml"})
    for (const char* solver : {"ipopt", "kleg-ipm"}) {
      SCOPED_TRACE(std::string(example) + ", " + solver);
      PlanningProblem pp = problemFrom(exampleText(example));
      const SolverResult result = solveQuietly(pp, solver);
      Plan plan = extractPlan(pp, result.x);
      const Solved s{std::move(pp), result, std::move(plan)};
      ASSERT_TRUE(s.result.converged()) << s.result.brief();
      const Scenario& scenario = *s.problem.scenario;
      const StonesTerrain& terrain = asStones(*scenario.environment.terrain);
      const double margin = scenario.planner.stone_margin;
      std::set<std::string> blocks;
      for (const auto& block : s.problem.problem.constraintBlocks()) blocks.insert(block->name());
      EXPECT_EQ(blocks.count("stone regions"), 1u);
      EXPECT_EQ(blocks.count("foothold regions"), 0u);
      for (const PlannedFoothold& f : s.plan.footholds) {
        const Eigen::Vector2d p = f.position.head<2>();
        const int k = terrain.stoneAt(p);
        ASSERT_GE(k, 0) << "leg " << f.leg << " at " << p.transpose() << " is on no stone";
        const Stone& stone = terrain.stones()[static_cast<std::size_t>(k)];
        EXPECT_GE(stone.inside(p), margin - 1e-6) << "leg " << f.leg << " at " << p.transpose();
        EXPECT_NEAR(f.position.z(), stone.height, 1e-6) << "leg " << f.leg;
      }
      // Integrated forward from its forces, the plan stays on itself.
      EXPECT_LT(resimulationError(s.problem, s.plan), 1e-5);
    }
}

TEST(StonePlans, OtherTerrainsHaveNoStoneRows) {
  const Solved s = solve(exampleText("gap.yaml"));
  for (const auto& block : s.problem.problem.constraintBlocks()) EXPECT_NE(block->name(), "stone regions");
}

}  // namespace
}  // namespace kleg::test
