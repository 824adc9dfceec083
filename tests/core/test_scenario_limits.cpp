/// The sizes and value bounds a scenario is held to (core/input/limits.h):
/// counts are checked before anything is built from them, refusals are
/// quick, and the largest accepted sizes load.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

/// Far above a linear check's second under sanitizers, far below a quadratic one's minutes.
constexpr double kQuickSeconds = 30.0;

struct Outcome {
  bool accepted = false;
  std::string key;      ///< the key an error names
  std::string message;  ///< the whole error
  double seconds = 0.0;
};

Outcome load(const std::string& yaml) {
  Outcome outcome;
  const auto start = std::chrono::steady_clock::now();
  try {
    scenarioFrom(yaml);
    outcome.accepted = true;
  } catch (const InputError& e) {
    outcome.key = e.key();
    outcome.message = e.what();
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

/// Refused naming `key`, quickly: the largest texts here take about a second
/// to parse under sanitizers, a quadratic check on them took minutes. The
/// bound leaves room for a loaded machine; the times are the benchmark's.
void expectRefused(const std::string& yaml, const std::string& key) {
  const Outcome o = load(yaml);
  EXPECT_FALSE(o.accepted) << "accepted";
  EXPECT_EQ(o.key, key) << o.message;
  EXPECT_LT(o.seconds, kQuickSeconds) << o.message;
}

void expectAccepted(const std::string& yaml) {
  const Outcome o = load(yaml);
  EXPECT_TRUE(o.accepted) << o.message;
}

const char* const kStanceGait = "  dt: 0.05\n  phases:\n    - {type: stance, duration: 1.0}\n";

std::string withEnvironment(const std::string& environment, const std::string& planner = "") {
  return quadrupedScenario(kStanceGait, "[0.3, 0.0]", "environment:\n" + environment + planner);
}

const char* const kPlannerOn = "planner: {enabled: true}\n";

/// A regular polygon of n vertices around (x, 3).
std::string polygon(int n, double x) {
  std::string text = "[";
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    text += (k ? ", [" : "[") + std::to_string(x + 0.5 * std::cos(a)) + ", " +
            std::to_string(3.0 + 0.5 * std::sin(a)) + "]";
  }
  return text + "]";
}

TEST(ScenarioLimits, APolygonOfOverAThousandVerticesIsRefusedAtOnce) {
  expectRefused(withEnvironment("  no_go:\n    - {polygon: " + polygon(60000, 2.0) + "}\n", kPlannerOn),
                "environment.no_go[0].polygon");
  expectAccepted(withEnvironment("  no_go:\n    - {polygon: " + polygon(1000, 2.0) + "}\n", kPlannerOn));
}

TEST(ScenarioLimits, TheVertexLimitHoldsForAllRegionsTogether) {
  expectRefused(withEnvironment("  no_go:\n    - {polygon: " + polygon(600, 2.0) + "}\n    - {polygon: " +
                                    polygon(400, 4.0) + "}\n    - {circle: [6, 3, 0.5]}\n",
                                kPlannerOn),
                "environment.no_go[2]");
}

std::string legs(int count) {
  std::string text = "robot:\n  mass: 30\n  nominal_height: 0.45\n  legs:\n"
                     "    - &leg {nominal: [0.3, 0.2, -0.45], range: [0.1, 0.1, 0.1]}\n";
  for (int k = 1; k < count; ++k) text += "    - *leg\n";
  return text + "task: {start: [0, 0], goal: [0, 0]}\ngait: {dt: 0.1, phases: [{type: stance, duration: 0.2}]}\n";
}

TEST(ScenarioLimits, AtMostSixtyFourLegs) {
  expectAccepted(legs(64));
  expectRefused(legs(65), "robot.legs");
  expectRefused(legs(20000), "robot.legs");
}

/// `count` one-interval stance phases, all aliases of the first.
std::string aliasedPhases(int count) {
  std::string text = "  dt: 0.01\n  phases:\n    - &p {type: stance, duration: 0.01}\n";
  for (int k = 1; k < count; ++k) text += "    - *p\n";
  return quadrupedScenario(text, "[0.0, 0.0]");
}

TEST(ScenarioLimits, AtMostFiftyThousandPhasesCountedBeforeTheyAreBuilt) {
  expectRefused(aliasedPhases(50001), "gait.phases");
  expectRefused(aliasedPhases(100000), "gait.phases");
}

TEST(ScenarioLimits, APatternOfTooManyPhasesIsRefusedBeforeItIsExpanded) {
  // 30 000 trot cycles of 4 phases each: 120 002 phases of one interval.
  expectRefused(quadrupedScenario("  dt: 0.05\n  pattern: {type: trot, cycles: 30000, swing: 0.05, stance: 0.05, "
                                  "settle: 0.05}\n"),
                "gait.pattern.cycles");
  // 2500 cycles: 10 002 phases, within the horizon and variable limits.
  expectAccepted(quadrupedScenario("  dt: 0.05\n  pattern: {type: trot, cycles: 2500, swing: 0.05, stance: 0.05, "
                                   "settle: 0.05}\n",
                                   "[0.0, 0.0]"));
}

std::string pushes(int count, const std::string& push = "{force: [0, 10, 0], start: 0.2, duration: 0.1}") {
  std::string text = "  external_force:\n";
  for (int k = 0; k < count; ++k) text += "    - " + push + "\n";
  return withEnvironment(text);
}

TEST(ScenarioLimits, AtMostAHundredPushes) {
  expectAccepted(pushes(100));
  expectRefused(pushes(101), "environment.external_force");
}

TEST(ScenarioPushes, APushOutsideTheHorizonIsRefusedNamingIt) {
  // The horizon is 1 s in intervals of 0.05 s.
  expectRefused(pushes(1, "{force: [0, 10, 0], start: 5.0, duration: 0.5}"), "environment.external_force[0].start");
  expectRefused(pushes(1, "{force: [0, 10, 0], start: 1.0}"), "environment.external_force[0].start");
  expectRefused(pushes(1, "{force: [0, 10, 0], start: -3.0, duration: 1.0}"),
                "environment.external_force[0].duration");
  // Between two interval midpoints (0.525 and 0.575): it would act on none.
  expectRefused(pushes(1, "{force: [0, 10, 0], start: 0.53, duration: 0.04}"),
                "environment.external_force[0].duration");
  expectAccepted(pushes(1, "{force: [0, 10, 0], start: -3.0, duration: 3.03}"));
  expectAccepted(pushes(1, "{force: [0, 10, 0], start: 0.97}"));
  expectRefused(withEnvironment("  external_force: {force: [0, 10, 0], start: 2.0}\n"),
                "environment.external_force.start");
}

TEST(ScenarioBounds, PhysicallyAbsurdValuesAreRefused) {
  expectRefused(withEnvironment("  friction: 10.5\n"), "environment.friction");
  expectAccepted(withEnvironment("  friction: 10\n"));
  expectRefused(withEnvironment("  gravity: 1000\n"), "environment.gravity");
  expectRefused(withEnvironment("  external_force: [0, 1e7, 0]\n"), "environment.external_force[1]");
  expectRefused(quadrupedRobot(1e6) + "task: {start: [0, 0], goal: [0, 0]}\ngait:\n" + kStanceGait, "robot.mass");
  expectRefused(quadrupedRobot(30.0, "  swing_height: 0.5\n") + "task: {start: [0, 0], goal: [0, 0]}\ngait:\n" +
                    kStanceGait,
                "robot.swing_height");
  expectAccepted(quadrupedRobot(30.0, "  swing_height: 0.45\n") + "task: {start: [0, 0], goal: [0, 0]}\ngait:\n" +
                 kStanceGait);
  expectRefused(quadrupedScenario(kStanceGait, "[1e300, 0.0]"), "task.goal[0]");
  expectRefused(quadrupedScenario(kStanceGait, "[20000, 0.0]"), "task.goal[0]");
  expectRefused(quadrupedScenario(kStanceGait, "[0, 0]", "planner: {enabled: true, time_limit: 1e300}\n"),
                "planner.time_limit");
}

TEST(ScenarioBounds, TerrainParametersThatOverflowTheGroundAreRefused) {
  expectRefused(withEnvironment("  terrain: {type: step, x: 0.5, height: 1e300}\n"), "environment.terrain.height");
  expectRefused(withEnvironment("  terrain: {type: flat, height: -2e4}\n"), "environment.terrain.height");
  expectRefused(withEnvironment("  terrain: {type: slope, x: 0.5, grade: 1e300}\n"), "environment.terrain.grade");
  expectRefused(withEnvironment("  terrain: {type: stairs, x: 0.5, rise: 1, run: 0.3, steps: 100000}\n"),
                "environment.terrain.steps");
  expectRefused(withEnvironment("  terrain: {type: rough, amplitude: 0.02, wavelength: 1e-300}\n"),
                "environment.terrain.wavelength");
  expectRefused(withEnvironment("  terrain: {type: rough, amplitude: 1e300, wavelength: 1}\n"),
                "environment.terrain.amplitude");
  expectRefused(withEnvironment("  no_go:\n    - {circle: [1e300, 0, 1]}\n", kPlannerOn),
                "environment.no_go[0].circle[0]");
}

TEST(ScenarioPlanner, AGapOrNoGoRegionWithoutTheTerrainPassIsRefused) {
  const Outcome gap = load(withEnvironment("  terrain: {type: gap, x: 0.1, width: 0.1}\n"));
  EXPECT_EQ(gap.key, "environment.terrain") << gap.message;
  EXPECT_NE(gap.message.find("planner.enabled: true"), std::string::npos) << gap.message;
  const Outcome no_go = load(withEnvironment("  no_go:\n    - {circle: [0.2, 0, 0.05]}\n"));
  EXPECT_EQ(no_go.key, "environment.no_go") << no_go.message;
  EXPECT_NE(no_go.message.find("planner.enabled: true"), std::string::npos) << no_go.message;
  expectAccepted(withEnvironment("  terrain: {type: gap, x: 0.1, width: 0.1}\n", kPlannerOn));
  expectAccepted(withEnvironment("  no_go:\n    - {circle: [0.2, 0, 0.05]}\n", kPlannerOn));
}

TEST(ScenarioGait, AGaitWithoutAnyContactIsRefused) {
  expectRefused(quadrupedScenario("  dt: 0.05\n  phases:\n    - {type: flight, duration: 0.3}\n"), "gait.phases");
  expectRefused(quadrupedScenario("  dt: 0.05\n  pattern: {type: pronk, cycles: 3, swing: 0.1, settle: 0}\n"),
                "gait.pattern");
}

/// The variable limit counts each model's knot state: a quadruped standing
/// 11 000 intervals has 6, 9 or 12 variables per knot and 12 per interval,
/// 198 006, 231 009 or 264 012 in all, so only the rigid body is refused.
TEST(ScenarioLimits, TheVariableLimitCountsTheModelsKnotState) {
  const std::string gait = "  dt: 0.001\n  phases:\n    - {type: stance, duration: 11.0}\n";
  const auto standing = [&](const std::string& model) {
    return "model: " + model + "\n" + quadrupedRobot(30.0, "  inertia: [0.5, 1.3, 1.6]\n") +
           "task: {start: [0.0, 0.0], goal: [0.0, 0.0]}\ngait:\n" + gait;
  };
  expectAccepted(standing("point_mass"));
  expectAccepted(standing("centroidal"));
  expectRefused(standing("rigid_body"), "gait.dt");
  const Outcome rigid = load(standing("rigid_body"));
  EXPECT_NE(rigid.message.find("264012 variables"), std::string::npos) << rigid.message;
}

}  // namespace
}  // namespace kleg::test
