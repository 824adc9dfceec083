/// Turning, task.start_yaw: the reference heading runs from ψ_start to ψ_goal
/// with zero rate at both ends, its rate is the derivative of the heading,
/// a quadruped turns on the spot with and without the terrain pass, and a
/// terrain-pass walk turns from its start heading to its goal heading.

#include <gtest/gtest.h>

#include <cmath>

#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain_pass/timed_path.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kQuarterTurn = M_PI / 2;
constexpr double kStep = 1e-6;  ///< [s]

/// ψ̇ against central differences of ψ at interior times of [0, T].
void expectRateIsTheDerivative(const ReferencePath& path, double horizon) {
  for (int k = 1; k < 40; ++k) {
    const double t = horizon * (k + 0.37) / 41.0;
    const double fd = (path.yaw(t + kStep) - path.yaw(t - kStep)) / (2 * kStep);
    EXPECT_NEAR(path.yawRate(t), fd, 1e-6 * (1.0 + std::abs(fd))) << "t = " << t;
  }
}

TEST(Turning, TheMinimumJerkHeadingRunsFromStartToGoalAtRestAtBothEnds) {
  const double T = 2.0;
  const MinimumJerkPath path(Vector3d(0, 0, 0.45), Vector3d(1, 0, 0.45), T, 0.3, 0.3 + kQuarterTurn);
  EXPECT_DOUBLE_EQ(path.yaw(0.0), 0.3);
  EXPECT_DOUBLE_EQ(path.yaw(T), 0.3 + kQuarterTurn);
  EXPECT_NEAR(path.yaw(T / 2), 0.3 + kQuarterTurn / 2, 1e-15);  // s(½) = ½
  EXPECT_EQ(path.yawRate(0.0), 0.0);
  EXPECT_EQ(path.yawRate(T), 0.0);
  EXPECT_NEAR(path.yawRate(T / 2), 1.875 * kQuarterTurn / T, 1e-14);  // s′(½) = 15/8
  expectRateIsTheDerivative(path, T);
  const MinimumJerkPath straight(Vector3d(0, 0, 0.45), Vector3d(1, 0, 0.45), T, -0.4, -0.4);
  for (double t : {0.0, 0.7, T}) {
    EXPECT_EQ(straight.yaw(t), -0.4);
    EXPECT_EQ(straight.yawRate(t), 0.0);
  }
}

double flatHeight(double, double, double) { return 0.45; }

TEST(Turning, ATimedPathTurnsFromStartToGoalAlongAnyWalk) {
  const double T = 3.0;
  // A bend: along +x, then up +y; ψ_walk = atan2(1, 1) = π/4.
  const std::vector<Vector2d> bend{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  const TimedPath follows(bend, T, M_PI / 4, M_PI / 4, flatHeight);
  const TimedPath turned(bend, T, -0.5, 2.5, flatHeight);
  // Whatever the tangent does at the ends (0 at the start, π/2 at the
  // goal), the path starts and ends at the task's headings, as written.
  EXPECT_NEAR(follows.yaw(0.0), M_PI / 4, 1e-12);
  EXPECT_NEAR(follows.yaw(T), M_PI / 4, 1e-12);
  EXPECT_NEAR(turned.yaw(0.0), -0.5, 1e-12);
  EXPECT_NEAR(turned.yaw(T), 2.5, 1e-12);
  for (const TimedPath* path : {&follows, &turned}) {
    EXPECT_EQ(path->yawRate(0.0), 0.0);
    EXPECT_EQ(path->yawRate(T), 0.0);
    expectRateIsTheDerivative(*path, T);
  }
  // A straight walk starts and ends exactly at the task's headings, the turn
  // taken the short way from the walk's own direction (−x here, ψ = ±π).
  const TimedPath backwards({{0.0, 0.0}, {-1.0, 0.0}}, T, 0.2, -0.3, flatHeight);
  EXPECT_NEAR(backwards.yaw(0.0), 0.2, 1e-12);
  EXPECT_NEAR(backwards.yaw(T), -0.3, 1e-12);
}

TEST(Turning, APointPathTurnsInPlaceWithTheMinimumJerkTiming) {
  const double T = 2.0;
  const TimedPath spot({{0.5, 0.5}}, T, 0.0, kQuarterTurn, flatHeight);
  EXPECT_EQ(spot.yaw(0.0), 0.0);
  EXPECT_EQ(spot.yaw(T), kQuarterTurn);
  EXPECT_EQ(spot.yawRate(0.0), 0.0);
  EXPECT_EQ(spot.yawRate(T), 0.0);
  EXPECT_NEAR(spot.yaw(0.6), kQuarterTurn * MinimumJerkPath::s(0.3), 1e-15);
  expectRateIsTheDerivative(spot, T);
  EXPECT_EQ(spot.position(1.0), Vector3d(0.5, 0.5, 0.45));
}

/// A trotting quadruped standing at the origin and turning a quarter turn left.
std::string turnOnTheSpot(const std::string& planner) {
  return quadrupedRobot() +
         "task: {start: [0.0, 0.0], goal: [0.0, 0.0], yaw: 1.5707963267948966, start_yaw: 0.0}\n"
         "gait:\n  dt: 0.05\n  pattern: {type: trot, cycles: 6, swing: 0.2, stance: 0.0, settle: 0.2}\n" +
         (planner.empty() ? "" : "environment: {terrain: {type: flat}}\nplanner: " + planner + "\n");
}

void expectATurnOnTheSpot(const std::string& yaml) {
  const Solved s = solve(yaml);
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const KnotReference& reference = s.problem.reference;
  EXPECT_EQ(reference.yaw.front(), 0.0);
  EXPECT_NEAR(reference.yaw.back(), kQuarterTurn, 1e-15);
  // The CoM stays put and every leg's last foothold lies a quarter turn
  // round from its first: the left front foot from ahead-left to behind-left.
  for (const Vector3d& c : s.plan.com) EXPECT_LT(c.head<2>().norm(), 0.02);
  const Scenario& scenario = *s.problem.scenario;
  for (int leg = 0; leg < scenario.robot.legCount(); ++leg) {
    const PlannedFoothold* first = nullptr;
    const PlannedFoothold* last = nullptr;
    for (const PlannedFoothold& f : s.plan.footholds) {
      if (f.leg != leg) continue;
      if (first == nullptr) first = &f;
      last = &f;
    }
    ASSERT_NE(last, nullptr);
    const Vector2d from = first->position.head<2>(), to = last->position.head<2>();
    const Vector2d quarter_turned(-from.y(), from.x());
    EXPECT_LT((to - quarter_turned).norm(), 0.1) << "leg " << leg << " at " << to.transpose();
  }
}

TEST(Turning, AQuadrupedTurnsOnTheSpot) { expectATurnOnTheSpot(turnOnTheSpot("")); }

TEST(Turning, AQuadrupedTurnsOnTheSpotWithTheTerrainPass) { expectATurnOnTheSpot(turnOnTheSpot(kPlanner)); }

TEST(Turning, ATurnOnTheSpotThatSweepsTheTrunkIntoARegionIsRefused) {
  // Facing +x and facing +y the trunk's corner keeps 0.065 m from the circle;
  // turned by about 15° it comes within 0.034 m, under body_clearance 0.05.
  const std::string yaml = turnOnTheSpot(kPlanner);
  const std::string circle = "environment: {terrain: {type: flat}, no_go: [{circle: [0.5, 0.5, 0.27]}]}";
  std::string near_region = yaml;
  near_region.replace(near_region.find("environment: {terrain: {type: flat}}"),
                      std::string("environment: {terrain: {type: flat}}").size(), circle);
  expectInputError(near_region, "task.start_yaw: the body cannot turn on the spot");
  std::string no_turn = near_region;
  const std::string from_east = "start_yaw: 0.0";
  no_turn.replace(no_turn.find(from_east), from_east.size(), "start_yaw: 1.5707963267948966");
  EXPECT_NO_THROW(passSeed(*scenarioFrom(no_turn)));
}

TEST(Turning, ATerrainPassWalkStartsAtTheStartHeadingAndEndsAtTheGoalHeading) {
  const auto s = scenarioFrom(quadrupedRobot() +
                              "environment: {terrain: {type: flat}}\n"
                              "task: {start: [0.0, 0.0], goal: [0.0, 1.0], yaw: 1.5707963267948966, start_yaw: 0}\n"
                              "gait:\n  dt: 0.05\n  pattern: {type: trot, cycles: 6, swing: 0.2, stance: 0.0, "
                              "settle: 0.2}\n"
                              "planner: " + kPlanner + "\n");
  const Seed seed = passSeed(*s);
  const double T = s->gait.duration();
  EXPECT_NEAR(seed.path->yaw(0.0), 0.0, 1e-9);  // facing +x
  EXPECT_NEAR(seed.path->yaw(T), kQuarterTurn, 1e-9);  // facing +y
  EXPECT_EQ(seed.path->yawRate(0.0), 0.0);
  EXPECT_EQ(seed.path->yawRate(T), 0.0);
  EXPECT_LT((seed.path->position(T).head<2>() - Vector2d(0.0, 1.0)).norm(), 1e-9);
}

TEST(Turning, AHeadingBeyondAWholeTurnIsTakenForDegrees) {
  const std::string gait = "}\ngait:\n  dt: 0.1\n  phases: [{type: stance, duration: 0.2}]\n";
  const auto refusal = [&](const std::string& headings) {
    return refusalOf(quadrupedRobot() + "task: {start: [0, 0], goal: [1, 0], " + headings + gait);
  };
  EXPECT_NE(refusal("yaw: 90").find("task.yaw: 90 rad is more than a whole turn; headings are in radians: did you "
                                    "mean 1.571 (90°)?"),
            std::string::npos)
      << refusal("yaw: 90");
  EXPECT_NE(refusal("yaw: 0, start_yaw: -7").find("task.start_yaw: -7 rad"), std::string::npos);
  // Each within a whole turn, the turn between them nearly two.
  EXPECT_EQ(refusal("yaw: 6.28, start_yaw: -6.28"), "");
}

TEST(Turning, TheStartHeadingIsTheGoalHeadingUnlessGiven) {
  const std::string task = "task: {start: [0, 0], goal: [1, 0], yaw: 0.7";
  const std::string gait = "}\ngait:\n  dt: 0.1\n  phases: [{type: stance, duration: 0.2}]\n";
  EXPECT_EQ(scenarioFrom(quadrupedRobot() + task + gait)->task.start_yaw, 0.7);
  EXPECT_EQ(scenarioFrom(quadrupedRobot() + task + ", start_yaw: -1.25" + gait)->task.start_yaw, -1.25);
  try {
    scenarioFrom(quadrupedRobot() + task + ", start_yaw: .nan" + gait);
    ADD_FAILURE() << "a start heading that is not a number was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("start_yaw"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kleg::test
