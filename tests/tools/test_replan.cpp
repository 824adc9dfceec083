/// Receding-horizon replanning (tools/replan): the plant integrates eqs
/// (1)–(2) exactly where they are polynomial, the closed loop without a push
/// follows the open-loop plan, warm-started windows take fewer iterations
/// than cold ones, and a push the planner is not told of is rejected.

#include <gtest/gtest.h>

#include <numeric>

#include "kleg/tools/replan/closed_loop.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using Eigen::Vector3d;

/// A 1.6 s trot over 0.6 m at dt 0.02, with `extra` top-level keys.
std::string trot(const std::string& extra = "") {
  return quadrupedScenario(threeCycleTrotGait(), "[0.6, 0.0]", extra);
}

SolverOptions quiet(const Scenario& s) {
  SolverOptions options = s.solver;
  options.verbose = false;
  return options;
}

ClosedLoopSettings settings(bool warm) {
  ClosedLoopSettings loop;
  loop.replan.horizon = 0.6;
  loop.replan.warm_start = warm;
  loop.deadline = 1e9;  // time is the benchmark's business
  return loop;
}

TEST(Plant, FallsAndSpinsAsTheEquationsSay) {
  const auto s = scenarioFrom(trot());
  const Plant plant(*s);
  BodyState start;
  start.com = Vector3d(0.0, 0.0, 1.0);
  start.lin_mom = Vector3d(30.0, 0.0, 0.0);  // 1 m/s for 30 kg
  start.ang_mom = Vector3d(0.0, 0.0, 2.0);
  PlantInput none;
  none.contact.assign(4, false);
  none.force.assign(4, Vector3d::Zero());
  none.foothold.assign(4, Vector3d::Zero());
  const BodyState later = plant.advance(start, none, 0.3);
  EXPECT_NEAR(later.com.x(), 0.3, 1e-12);
  EXPECT_NEAR(later.com.z(), 1.0 - 0.5 * 9.81 * 0.09, 1e-12);
  EXPECT_NEAR(later.lin_mom.z(), -30.0 * 9.81 * 0.3, 1e-9);
  EXPECT_EQ(later.ang_mom, start.ang_mom);
  // One foot 0.1 m ahead pushing up m g: no fall, a torque −0.1 m g about y.
  PlantInput foot = none;
  foot.contact[0] = true;
  foot.force[0] = Vector3d(0.0, 0.0, 30.0 * 9.81);
  foot.foothold[0] = Vector3d(0.1, 0.0, 0.0);
  BodyState still;
  still.com = Vector3d(0.0, 0.0, 0.45);
  const BodyState held = plant.advance(still, foot, 0.2);
  EXPECT_NEAR((held.com - still.com).norm(), 0.0, 1e-12);
  EXPECT_NEAR(held.ang_mom.y(), -0.1 * 30.0 * 9.81 * 0.2, 1e-9);
}

TEST(Replanning, WithoutAPushTheClosedLoopFollowsTheOpenLoopPlan) {
  const auto s = scenarioFrom(trot());
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_TRUE(run.first_plan.converged());
  ASSERT_EQ(run.ticks.size(), 80u);
  EXPECT_EQ(run.failedSolves(), 0);
  double worst = 0.0;
  for (const TickRecord& tick : run.ticks) {
    worst = std::max(worst, (tick.state.com - tick.planned_com).norm());
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT((run.final_state.com.head<2>() - Eigen::Vector2d(0.6, 0.0)).norm(), 0.01);
}

TEST(Replanning, WarmStartedWindowsTakeFewerIterationsThanColdOnes) {
  const auto s = scenarioFrom(trot());
  const ClosedLoopRun warm = runClosedLoop(s, quiet(*s), settings(true));
  const ClosedLoopRun cold = runClosedLoop(s, quiet(*s), settings(false));
  ASSERT_EQ(warm.ticks.size(), cold.ticks.size());
  int warm_iterations = 0, cold_iterations = 0;
  for (std::size_t k = 1; k < warm.ticks.size(); ++k) {
    EXPECT_TRUE(warm.ticks[k].warm);
    EXPECT_FALSE(cold.ticks[k].warm);
    warm_iterations += warm.ticks[k].iterations;
    cold_iterations += cold.ticks[k].iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
}

/// Per solver: the loop from the previous solution shifted, with its
/// multipliers, against the loop from the plain guess of every window.
class WarmStartBySolver : public ::testing::TestWithParam<std::string> {};

TEST_P(WarmStartBySolver, WarmStartedWindowsWithTheirMultipliersTakeFewerIterations) {
  const auto s = scenarioFrom(trot("solver: {name: " + GetParam() + "}\n"));
  const ClosedLoopRun warm = runClosedLoop(s, quiet(*s), settings(true));
  const ClosedLoopRun cold = runClosedLoop(s, quiet(*s), settings(false));
  ASSERT_TRUE(warm.first_plan.converged());
  ASSERT_EQ(warm.ticks.size(), cold.ticks.size());
  EXPECT_EQ(warm.failedSolves(), 0);
  EXPECT_EQ(cold.failedSolves(), 0);
  int warm_iterations = 0, cold_iterations = 0, fewer = 0, more = 0;
  for (std::size_t k = 1; k + 1 < warm.ticks.size(); ++k) {
    warm_iterations += warm.ticks[k].iterations;
    cold_iterations += cold.ticks[k].iterations;
    fewer += warm.ticks[k].iterations < cold.ticks[k].iterations;
    more += warm.ticks[k].iterations > cold.ticks[k].iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
  EXPECT_GT(fewer, more);
}

TEST_P(WarmStartBySolver, WithoutAPushTheClosedLoopFollowsTheOpenLoopPlan) {
  const auto s = scenarioFrom(trot("solver: {name: " + GetParam() + "}\n"));
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_TRUE(run.first_plan.converged());
  EXPECT_EQ(run.failedSolves(), 0);
  double worst = 0.0;
  for (const TickRecord& tick : run.ticks) worst = std::max(worst, (tick.state.com - tick.planned_com).norm());
  EXPECT_LT(worst, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Solvers, WarmStartBySolver, ::testing::Values("kleg-ipm", "ipopt"));

TEST(Replanning, WindowsOfOneShapeAreAssembledOnce) {
  const auto s = scenarioFrom(trot());
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  const int assembled = run.assembledWindows();
  EXPECT_GT(assembled, 0);
  // The trot repeats every 20 intervals: the windows from 30 to 40 are
  // those from 10 to 20 a cycle later, with the same feet down.
  EXPECT_LE(assembled, static_cast<int>(run.ticks.size()) - 10);
  for (const TickRecord& tick : run.ticks) EXPECT_EQ(tick.status, SolverStatus::kConverged);
}

TEST(Replanning, TheLoopRejectsAPushTheOpenLoopPlanDriftsUnder) {
  const auto s = scenarioFrom(trot("simulation:\n  pushes: {force: [0, 60, 0], start: 0.4, duration: 0.2}\n"));
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_TRUE(run.first_plan.converged());
  const Eigen::Vector2d goal(0.6, 0.0);
  const double open_error = (run.open_loop.back().com.head<2>() - goal).norm();
  const double closed_error = (run.final_state.com.head<2>() - goal).norm();
  EXPECT_GT(open_error, 0.2);
  EXPECT_LT(closed_error, 0.05);
  EXPECT_LT(closed_error, open_error / 5);
}

}  // namespace
}  // namespace kleg::test
