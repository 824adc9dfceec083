/// The pre-check that the feet can carry the weight (core/scenario/
/// weight_support_check.h): it refuses what no solver could plan, names the
/// force that would do, and never refuses a gait that just suffices.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/weight_support_check.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr double kWeight = 30.0 * 9.81;  // [N], quadrupedRobot's

/// Standing for 0.4 s on four feet of at most `f_max` each.
std::string standingWith(double f_max, const std::string& task_extra = "", const std::string& environment = "") {
  return quadrupedRobot(30.0, "  max_normal_force: " + std::to_string(f_max) + "\n") +
         "task: {start: [0.0, 0.0], goal: [0.0, 0.0]" + task_extra + "}\n" + environment +
         "gait:\n  dt: 0.05\n  phases:\n    - {type: stance, duration: 0.4}\n";
}

TEST(WeightSupportCheck, FourFeetJustAboveAQuarterOfTheWeightStandAndPlan) {
  const auto scenario = scenarioFrom(standingWith(1.01 * kWeight / 4));
  const VerticalImpulse impulse = verticalImpulse(*scenario);
  EXPECT_NEAR(impulse.needed, kWeight * 0.4, 1e-9);
  EXPECT_NEAR(impulse.foot_seconds, 4 * 0.4, 1e-12);
  // The bound is tight: the solver finds the plan that needs all but 1 % of it.
  const SolverResult result = solveQuietly(assemble(scenario), "kleg-ipm");
  EXPECT_TRUE(result.converged()) << result.brief();
}

TEST(WeightSupportCheck, FourFeetJustBelowAQuarterOfTheWeightAreRefusedWithTheForceThatWould) {
  const std::string text = refusalOf(standingWith(0.99 * kWeight / 4));
  EXPECT_NE(text.find("robot.max_normal_force: 72.84 N per foot carries at most 116.5 N s"), std::string::npos) << text;
  EXPECT_NE(text.find("raise it to at least 73.5"), std::string::npos) << text;
}

TEST(WeightSupportCheck, ATrotOnTwoFeetNeedsHalfTheWeightEach) {
  const std::string robot = quadrupedRobot(30.0, "  max_normal_force: 100\n");
  const std::string trot = "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\ngait:\n  dt: 0.05\n"
                           "  pattern: {type: trot, cycles: 2, swing: 0.3, stance: 0.1}\n";
  EXPECT_NE(refusalOf(robot + trot).find("robot.max_normal_force"), std::string::npos);
  EXPECT_EQ(refusalOf(quadrupedRobot(30.0, "  max_normal_force: 200\n") + trot), "");
}

TEST(WeightSupportCheck, ABodyThatMayEndFallingIsNotHeldToIt) {
  EXPECT_EQ(refusalOf(standingWith(10.0, ", final: {rest: false}")), "");
}

TEST(WeightSupportCheck, AnUpwardPushAndAnUpwardStartCarryPartOfTheWeight) {
  // 0.4 s of 100 N upwards, and 10 kg m/s upwards at the start.
  const std::string lift = "environment: {external_force: {force: [0, 0, 100], start: 0.0, duration: 0.4}}\n";
  const VerticalImpulse pushed = verticalImpulse(*scenarioFrom(standingWith(100.0, "", lift)));
  EXPECT_NEAR(pushed.needed, (kWeight - 100.0) * 0.4, 1e-9);
  const VerticalImpulse rising =
      verticalImpulse(*scenarioFrom(standingWith(100.0, ", start_state: {lin_mom: [0, 0, 10]}")));
  EXPECT_NEAR(rising.needed, kWeight * 0.4 - 10.0, 1e-9);
}

TEST(WeightSupportCheck, OnASlopeTheFrictionConeLendsVerticalForce) {
  // A foot's force F_n n + F_t: on a tilted surface up to F_n √(1 + 2μ²) of it is vertical.
  const std::string slope = "environment: {friction: 0.7, terrain: {type: slope, x: -1.0, grade: 0.3}}\n"
                            "planner: {enabled: true}\n";  // the body follows a slope only through the pass
  const VerticalImpulse impulse = verticalImpulse(*scenarioFrom(standingWith(100.0, "", slope)));
  EXPECT_NEAR(impulse.most, 1.6 * 100.0 * std::sqrt(1.0 + 2.0 * 0.49), 1e-9);
}

}  // namespace
}  // namespace kleg::test
