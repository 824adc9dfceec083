/// The terrain pass's limits are scenario keys: each default lets a world
/// through that the tightened limit refuses, and the refusal names the key
/// and where it bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "kleg/core/terrain_pass/pass_text.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

TEST(TerrainPassLimits, TheDefaultsAreTheLimitsTheExamplesWereMadeWith) {
  const auto s = scenarioFrom(passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2));
  const PlannerSettings& p = s->planner;
  EXPECT_EQ(p.max_body_slope, 0.4);
  EXPECT_EQ(p.max_foothold_slope, 0.5);
  EXPECT_EQ(p.step_reach_share, 0.9);
  EXPECT_EQ(p.body_clearance, 0.05);
  EXPECT_EQ(p.foot_clearance, 0.03);
  EXPECT_EQ(p.area_margin, 0.5);
  EXPECT_EQ(p.max_detour, 2.0);
  EXPECT_EQ(p.max_ground_cells, 2.5e5);
}

TEST(TerrainPassLimits, EachKeyIsReadAndRefusedWhenNotPositiveAndFinite) {
  for (const char* key : {"max_body_slope", "max_foothold_slope", "step_reach_share", "body_clearance",
                          "foot_clearance", "area_margin", "max_detour", "max_ground_cells"}) {
    SCOPED_TRACE(key);
    const auto s = scenarioFrom(passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2,
                                             plannerWith(std::string(key) + ": 0.75")));
    const PlannerSettings& p = s->planner;
    const double read[] = {p.max_body_slope, p.max_foothold_slope, p.step_reach_share, p.body_clearance,
                           p.foot_clearance, p.area_margin, p.max_detour, p.max_ground_cells};
    EXPECT_EQ(std::count(std::begin(read), std::end(read), 0.75), 1);
    for (const char* bad : {"0", "-1", ".inf", ".nan"}) {
      try {
        scenarioFrom(passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2,
                                  plannerWith(std::string(key) + ": " + bad)));
        ADD_FAILURE() << key << ": " << bad << " was accepted";
      } catch (const InputError& e) {
        EXPECT_EQ(e.key(), std::string("planner.") + key) << e.what();
        EXPECT_NE(std::string(e.what()).find("test.yaml:"), std::string::npos) << e.what();
      }
    }
  }
  expectInputError(passScenario("{terrain: {type: flat}}", "[0.5, 0.0]", 2, plannerWith("step_reach_share: 1.5")),
                   "planner.step_reach_share: must be at most 1");
}

/// A world the default limits let through, and the same world with one limit
/// tightened, refused by a message naming that limit's key and value.
struct LimitCase {
  const char* name;
  std::string environment;
  std::string goal;
  std::string tightened;  ///< planner keys
  std::string refusal;    ///< words of the message
};

void PrintTo(const LimitCase& c, std::ostream* os) { *os << c.name; }

class EveryLimit : public testing::TestWithParam<LimitCase> {};

TEST_P(EveryLimit, PassesByDefaultAndRefusesByNameWhenTightened) {
  const LimitCase& c = GetParam();
  EXPECT_NO_THROW(passSeed(*scenarioFrom(passScenario(c.environment, c.goal, 7))));
  expectInputError(passScenario(c.environment, c.goal, 7, plannerWith(c.tightened, 0.3)), c.refusal);
}

/// A circle beside the start: 0.3 m from the legs' reach box, 0.4 m from
/// the nominal feet.
const std::string kCircleBeside = "{no_go: [{circle: [0.0, 0.8, 0.2]}]}";
/// Two circles either side of the way from (0, 0) to (2, 0), at x = 1: the
/// legs' reach box passes 0.4 m from each, where its width leaves no way
/// round that keeps 0.5 m from both.
const std::string kGate = "{no_go: [{circle: [1.0, 0.9, 0.2]}, {circle: [1.0, -0.9, 0.2]}]}";
/// A circle across the straight line and a wall below it: the way round
/// passes above the circle, up to y ≈ 0.45.
const std::string kAbove =
    "{no_go: [{circle: [0.75, -0.05, 0.15]}, {polygon: [[0.6, -2.6], [0.9, -2.6], [0.9, -0.85], [0.6, -0.85]]}]}";

INSTANTIATE_TEST_SUITE_P(
    TerrainPassLimits, EveryLimit,
    testing::Values(
        LimitCase{"body_slope", "{terrain: {type: slope, x: 0.3, grade: 0.2}}", "[1.5, 0.0]", "max_body_slope: 0.15",
                  "the body slope 0.2 at (1.50, 0.00) exceeds planner.max_body_slope 0.15"},
        LimitCase{"foothold_slope", "{terrain: {type: slope, x: 0.3, grade: 0.2}}", "[1.5, 0.0]",
                  "max_foothold_slope: 0.15", "are steeper than planner.max_foothold_slope 0.15 (the gentlest 0.2)"},
        LimitCase{"step", "{terrain: {type: step, x: 0.75, height: 0.17}}", "[1.5, 0.0]", "step_reach_share: 0.5",
                  "m in height, more than planner.step_reach_share 0.5 of the legs' vertical reach 0.2 m"},
        LimitCase{"body_clearance", kGate, "[2.0, 0.0]", "body_clearance: 0.5",
                  "comes within 0.4 m of a no-go region, closer than planner.body_clearance 0.5 m"},
        LimitCase{"foot_clearance", kCircleBeside, "[1.0, 0.0]", "foot_clearance: 0.7",
                  "leg LF at (0.00, 0.00) has no foothold within reach"},
        LimitCase{"foot_clearance_named", kCircleBeside, "[1.0, 0.0]", "foot_clearance: 0.7",
                  "of its 117 cells, 117 are within planner.foot_clearance 0.7 m of a no-go region (the farthest 0.659 m)"},
        LimitCase{"area_margin", kAbove, "[1.5, 0.0]", "area_margin: 0.05", "planner.area_margin 0.05 m"},
        LimitCase{"max_detour", kAbove, "[1.5, 0.0]", "max_detour: 0.2", "planner.max_detour 0.2 m of the line"},
        LimitCase{"ground_cells", "{terrain: {type: flat}}", "[1.5, 0.0]", "max_ground_cells: 1000",
                  "ground cells of 0.025 m, more than planner.max_ground_cells 1e+03"}),
    [](const testing::TestParamInfo<LimitCase>& info) { return std::string(info.param.name); });

TEST(TerrainPassLimits, AValueBesideItsLimitIsWrittenRounded) {
  EXPECT_EQ(numberBeside(0.4004, 0.4), "0.4004");
  EXPECT_EQ(numberBeside(0.0401, 0.05), "0.0401");
  EXPECT_EQ(numberBeside(0.04999999999999996, 0.05), "just under 0.05");
  EXPECT_EQ(numberBeside(0.40000000001, 0.4), "just over 0.4");
}

TEST(TerrainPassLimits, NoFootholdIsSteeperThanTheFrictionAllows) {
  // The walk ends 0.3 m before a 0.4 slope: the front feet's nominal places
  // at the end lie on it, the flat ground before it within their reach. A
  // foot on slope s needs μ ≥ s.
  const auto footholdSlopes = [](double friction) {
    const std::string world =
        "{friction: " + std::to_string(friction) + ", terrain: {type: slope, x: 0.8, grade: 0.4}}";
    const auto s = scenarioFrom(passScenario(world, "[0.5, 0.0]", 2));
    const Terrain& terrain = *s->environment.terrain;
    std::vector<double> slopes;
    for (const auto& f : passSeed(*s).footholds) slopes.push_back(terrain.gradient(f->x(), f->y()).norm());
    return slopes;
  };
  const std::vector<double> grippy = footholdSlopes(0.7), slippery = footholdSlopes(0.3);
  // With μ = 0.7 the slope is good ground (planner.max_foothold_slope 0.5) and some foot stands on it …
  EXPECT_GT(*std::max_element(grippy.begin(), grippy.end()), 0.39);
  // … with μ = 0.3 none does.
  for (std::size_t r = 0; r < slippery.size(); ++r) EXPECT_LE(slippery[r], 0.3) << "run " << r;
}

TEST(TerrainPassLimits, GroundSteeperThanTheFrictionAllowsIsRefusedNamingTheFriction) {
  const std::string slope = "terrain: {type: slope, x: 0.3, grade: 0.2}}";
  EXPECT_NO_THROW(passSeed(*scenarioFrom(passScenario("{friction: 0.3, " + slope, "[1.5, 0.0]", 7))));
  expectInputError(passScenario("{friction: 0.15, " + slope, "[1.5, 0.0]", 7, plannerWith("", 0.3)),
                   "has no foothold within reach: of its 117 cells, 117 are steeper than "
                   "environment.friction 0.15 allows (a foot on slope s needs μ ≥ s; the gentlest 0.2)");
}

/// A 40 kg biped walking up three stairs of 10 cm rise and 25 cm run onto the
/// landing: their mean slope is 0.4.
std::string bipedOnStairs(const std::string& planner) {
  return "robot:\n"
         "  mass: 40.0\n"
         "  nominal_height: 0.8\n"
         "  legs:\n"
         "    - {name: L, nominal: [0.0, 0.1, -0.8], range: [0.25, 0.05, 0.1]}\n"
         "    - {name: R, nominal: [0.0, -0.1, -0.8], range: [0.25, 0.05, 0.1]}\n"
         "environment: {friction: 0.8, terrain: {type: stairs, x: 0.3, rise: 0.1, run: 0.25, steps: 3}}\n"
         "task: {start: [0.0, 0.0], goal: [1.4, 0.0]}\n"
         "gait:\n  dt: 0.05\n  pattern: {type: walk, cycles: 6, swing: 0.3, stance: 0.1, settle: 0.2}\n"
         "planner: " + planner + "\n";
}

TEST(TerrainPassLimits, ABipedClimbsStairsOfSlope04OnlyWithTheBodySlopeLimitRaised) {
  expectInputError(bipedOnStairs(plannerWith("", 0.3)), "exceeds planner.max_body_slope 0.4");

  const Solved s = solve(bipedOnStairs(plannerWith("max_body_slope: 0.5")));
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const Terrain& terrain = *s.problem.scenario->environment.terrain;
  for (const PlannedFoothold& f : s.plan.footholds)
    EXPECT_LT(std::abs(f.position.z() - terrain.height(f.position.x(), f.position.y())), 1e-6) << "leg " << f.leg;
  EXPECT_NEAR(s.plan.footholds.back().position.z(), 0.3, 1e-6);  // on the landing
  EXPECT_GT(s.plan.com.back().z(), 0.3 + 0.7);
}

}  // namespace
}  // namespace kleg::test
