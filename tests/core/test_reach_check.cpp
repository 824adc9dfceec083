/// The pre-check that the reach boxes can hold the feet at the written
/// timing (core/scenario/reach_check.h): it passes every example, refuses a
/// goal too far for the gait and a height the legs cannot reach, and keeps
/// out of what it does not cover.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kleg/core/scenario/reach_check.h"
#include "kleg/phases/gait_builder.h"
#include "solvers/jump_plugin.h"
#include "support/example_scenarios.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

/// A walk of one cycle (each leg lifted alone for 0.2 s between two 0.2 s
/// stances, dt 0.05) to `goal`; `robot_extra` goes into the robot section.
std::string walkTo(const std::string& goal, const std::string& robot_extra = "  max_normal_force: 400\n",
                   const std::string& extra = "") {
  return quadrupedRobot(30.0, robot_extra) + "task: {start: [0.0, 0.0], goal: " + goal + "}\n" + extra +
         "gait:\n  dt: 0.05\n  pattern: {type: wave, cycles: 1, swing: 0.2, stance: 0.0, settle: 0.2}\n";
}

TEST(ReachCheck, EveryExamplePassesAndMostAreChecked) {
  loadPhasePlugin(jumpPlugin(), SourceLocation{"--plugin", 0});  // quadruped_jump's phase
  int checked = 0;
  for (const auto& example : loadableExamples()) {
    SCOPED_TRACE(example.string());
    std::shared_ptr<const Scenario> scenario;
    ASSERT_NO_THROW(scenario = std::make_shared<Scenario>(loadScenarioFile(example.string())));
    EXPECT_EQ(reachVerdict(*scenario).message, "");
    if (reachCheckSkipped(*scenario).empty()) ++checked;
  }
  EXPECT_GE(checked, 10);  // the flat-ground examples with a fixed heading
}

TEST(ReachCheck, AWalkReachesHalfAMetreButNotOne) {
  EXPECT_EQ(refusalOf(walkTo("[0.5, 0.0]")), "");
  // LH stands from the start until LF lands again at 0.4 s, LF from then
  // to the end: 2 × 0.15 m each; the last interval's momentum adds
  // Δt² 4 μ f_max / m = 0.0933 m.
  EXPECT_EQ(refusalOf(walkTo("[1.0, 0.0]")),
            "test.yaml:10: task.goal: the CoM must move 1 m along x from start to goal, but with the written timing "
            "the reach boxes let it move at most 0.693 m (LH's foot, down from t = 0 to 0.4 s, 0.3 m; LF's foot, "
            "down from t = 0.4 to 1.15 s, 0.3 m; the momentum robot.max_normal_force allows from t = 1.15 to 1.2 s, "
            "0.0933 m): lengthen the phases or bring the goal closer");
  EXPECT_EQ(refusalOf(walkTo("[0.69, 0.0]")), "");  // just within the bound
}

TEST(ReachCheck, SidewaysTheBoxesAreNarrower) {
  EXPECT_EQ(refusalOf(walkTo("[0.0, 0.3]")), "");
  EXPECT_NE(refusalOf(walkTo("[0.0, 0.6]")).find("task.goal: the CoM must move 0.6 m along y"), std::string::npos);
}

TEST(ReachCheck, TheBoxesTurnWithAFixedHeading) {
  // Facing +y, the walk's forward reach lies along the world's y.
  EXPECT_EQ(refusalOf(walkTo("[0.0, 0.5], yaw: 1.5707963267948966")), "");
  EXPECT_NE(refusalOf(walkTo("[0.0, 1.0], yaw: 1.5707963267948966")).find("along x of the heading"),
            std::string::npos);
}

TEST(ReachCheck, WithoutAForceLimitTheLastIntervalMayCarryTheBodyAnywhere) {
  // Unbounded forces can move the CoM any distance in one interval: no refusal is certain.
  EXPECT_EQ(refusalOf(walkTo("[1.0, 0.0]", "")), "");
}

TEST(ReachCheck, ABodyTooHighForTheLegsIsRefusedAtItsHeight) {
  const std::string robot = quadrupedRobot();
  std::string high = smallTrot();
  high.replace(high.find("nominal_height: 0.45"), 20, "nominal_height: 0.70");
  const std::string text = refusalOf(high);
  EXPECT_NE(text.find("test.yaml:3: robot.nominal_height: the CoM starts 0.7 m above the ground, but LF's reach box "
                      "holds its foot 0.35 to 0.55 m below the CoM: it cannot touch the ground at t = 0 s"),
            std::string::npos)
      << text;
  std::string low = smallTrot();
  low.replace(low.find("nominal_height: 0.45"), 20, "nominal_height: 0.30");
  EXPECT_NE(refusalOf(low).find("the CoM starts 0.3 m above the ground, but LF's"), std::string::npos);
  std::string edge = smallTrot();  // the box's lower face: still in reach
  edge.replace(edge.find("nominal_height: 0.45"), 20, "nominal_height: 0.55");
  EXPECT_EQ(refusalOf(edge), "");
}

TEST(ReachCheck, WhatItDoesNotCoverIsLeftToTheSolver) {
  std::string high = walkTo("[1.0, 0.0]");
  high.replace(high.find("nominal_height: 0.45"), 20, "nominal_height: 0.70");
  EXPECT_NE(refusalOf(high), "");
  EXPECT_EQ(refusalOf("model: rigid_body\n" + walkTo("[1.0, 0.0]", "  max_normal_force: 400\n  inertia: [0.5, 1.3, 1.6]\n")), "");
  EXPECT_EQ(refusalOf(walkTo("[1.0, 0.0], start_yaw: 0.1")), "");  // the heading turns
  EXPECT_EQ(refusalOf(walkTo("[1.0, 0.0]", "  max_normal_force: 400\n", "planner: {enabled: true}\n")), "");
  const auto turning = scenarioFrom(walkTo("[1.0, 0.0], start_yaw: 0.1"));
  EXPECT_EQ(reachCheckSkipped(*turning), "the heading turns");
}

TEST(ReachCheck, AFlightIsNeverRefusedForItsFeet) {
  // Nothing holds the body in the air: only the momentum bounds its path.
  const std::string jump = quadrupedRobot(30.0, "  max_normal_force: 800\n") +
                           "task: {start: [0.0, 0.0], goal: [0.4, 0.0]}\n"
                           "gait:\n  dt: 0.05\n  phases:\n    - {type: stance, duration: 0.3}\n"
                           "    - {type: flight, duration: 0.2}\n    - {type: stance, duration: 0.3}\n";
  const auto scenario = scenarioFrom(jump);
  EXPECT_EQ(reachCheckSkipped(*scenario), "");
  EXPECT_EQ(reachVerdict(*scenario).message, "");
}

}  // namespace
}  // namespace kleg::test
