/// A moving start (task.start_state, task.start_time, task.stance_feet): a
/// plan restarted from a mid-gait state of another plan, with the feet that
/// are down where that plan put them, is the rest of that plan; a start with
/// momentum moves off at once; the keys at their defaults change nothing.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using Eigen::Vector3d;

std::string vectorText(const Vector3d& v) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return text;
}

Vector3d at(const SolverResult& result, int index) { return result.x.segment<3>(index); }

/// The small trot at dt 0.05 with extra task keys (indented four spaces).
std::string trotWithTask(const std::string& task_keys) {
  return quadrupedRobot() +
         "task:\n"
         "  start: [0.0, 0.0]\n"
         "  goal: [0.3, 0.0]\n" + task_keys +
         "gait:\n" + smallTrotGait();
}

TEST(MovingStart, ARestartFromMidGaitReproducesTheRestOfThePlan) {
  const PlanningProblem whole = problemFrom(trotWithTask(""));
  const SolverResult full = solveQuietly(whole);
  ASSERT_TRUE(full.converged()) << full.brief();
  const Layout& L = whole.layout;
  const int n0 = 7;  // t_0 = 0.35 s, in the middle of the LF–RH support
  std::string keys = "  start_time: 0.35\n  start_state:\n";
  keys += "    com: " + vectorText(at(full, L.comIndex(n0))) + "\n";
  keys += "    lin_mom: " + vectorText(at(full, L.linMomIndex(n0))) + "\n";
  keys += "    ang_mom: " + vectorText(at(full, L.angMomIndex(n0))) + "\n";
  keys += "  stance_feet:\n";
  for (int leg : {0, 3})
    keys += "    " + whole.scenario->robot.legs[static_cast<std::size_t>(leg)].name + ": " +
            vectorText(at(full, L.footholdIndex(n0, leg))) + "\n";
  const PlanningProblem rest = problemFrom(trotWithTask(keys));
  const Layout& R = rest.layout;
  ASSERT_EQ(R.interval_count, L.interval_count - n0);
  const SolverResult tail = solveQuietly(rest);
  ASSERT_TRUE(tail.converged()) << tail.brief();
  for (int i = 0; i <= R.interval_count; ++i) {
    EXPECT_LT((at(tail, R.comIndex(i)) - at(full, L.comIndex(n0 + i))).norm(), 1e-4) << "knot " << i;
    EXPECT_LT((at(tail, R.linMomIndex(i)) - at(full, L.linMomIndex(n0 + i))).norm(), 1e-3) << "knot " << i;
  }
  for (int i = 0; i < R.interval_count; ++i)
    for (int leg = 0; leg < 4; ++leg) {
      ASSERT_EQ(R.schedule->inContact(i, leg), L.schedule->inContact(n0 + i, leg));
      if (!R.schedule->inContact(i, leg)) continue;
      EXPECT_LT((at(tail, R.forceIndex(i, leg)) - at(full, L.forceIndex(n0 + i, leg))).norm(), 0.05)
          << "interval " << i << " leg " << leg;
      EXPECT_LT((at(tail, R.footholdIndex(i, leg)) - at(full, L.footholdIndex(n0 + i, leg))).norm(), 1e-4)
          << "interval " << i << " leg " << leg;
    }
}

TEST(MovingStart, AStartWithMomentumMovesOffAtOnce) {
  const PlanningProblem pp =
      problemFrom(trotWithTask("  start_state:\n    com: [0.0, 0.05, 0.45]\n    lin_mom: [6.0, 0.0, 0.0]\n"));
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Layout& L = pp.layout;
  EXPECT_NEAR((at(result, L.comIndex(0)) - Vector3d(0.0, 0.05, 0.45)).norm(), 0.0, 1e-6);
  // Eq (5): c_1 = c_0 + Δt l_0 / m, with l_0 = 6 kg m/s and m = 30 kg.
  EXPECT_NEAR(at(result, L.comIndex(1)).x(), 0.05 * 6.0 / 30.0, 1e-6);
  EXPECT_NEAR(at(result, L.comIndex(L.interval_count)).x(), 0.3, 1e-6);  // the goal still holds
}

TEST(MovingStart, TheKeysAtTheirDefaultsChangeNothing) {
  const PlanningProblem plain = problemFrom(trotWithTask(""));
  const PlanningProblem given = problemFrom(trotWithTask(
      "  start_time: 0.0\n  start_state: {com: [0.0, 0.0, 0.45], lin_mom: [0, 0, 0], ang_mom: [0, 0, 0]}\n"));
  ASSERT_EQ(plain.problem.variableCount(), given.problem.variableCount());
  ASSERT_EQ(plain.problem.constraintCount(), given.problem.constraintCount());
  const SolverResult a = solveQuietly(plain), b = solveQuietly(given);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.objective, b.objective);
}

TEST(MovingStart, AStanceFootStaysWhereItIs) {
  const PlanningProblem pp = problemFrom(trotWithTask("  stance_feet:\n    LF: [0.40, 0.22, 0.0]\n"));
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  EXPECT_LT((at(result, pp.layout.footholdIndex(0, 0)) - Vector3d(0.40, 0.22, 0.0)).norm(), 1e-6);
}

}  // namespace
}  // namespace kleg::test
