/// The elastic stance of a receding window (core/problem/elastic_start.h):
/// the reach rows of a foot held from the window's start take an L1 slack
/// over the rest of its contact run, where the body's orientation is a
/// variable. A window whose start puts such a foot
/// out of reach has no solution without them and one with them, its slack
/// what the foot lies outside its box; a window that meets its boxes keeps
/// its optimum; the slacks are states of their rows' knots; a centroidal
/// window has none.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kleg/core/problem/elastic_start.h"
#include "kleg/core/problem/window_update.h"
#include "kleg/solvers/solver_registry.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

std::string trot(const std::string& model) {
  return "model: " + model + "\n" + quadrupedRobot(30.0, "  inertia: [0.5, 1.3, 1.6]\n") +
         "task: {start: [0.0, 0.0], goal: [0.6, 0.0]}\n"
         "gait:\n" + threeCycleTrotGait();
}

/// Intervals 12 to 19 of the trot have legs 0 and 3 down: leg 0's run in
/// the window from interval 12.
constexpr int kHeldIntervals = 8;

/// The window of `plan` from interval 12 (legs 0 and 3 down), 15 intervals
/// long, moving ahead at 0.3 m/s, pitched by `pitch` [rad] (rigid body),
/// with leg 0 standing `beyond` [m] ahead of the front of its box (inside it
/// where negative) and its slacks as `elastic` says.
std::shared_ptr<const Scenario> window(const Scenario& plan, double beyond, bool elastic, double pitch = 0.0) {
  auto w = std::make_shared<Scenario>(plan);
  const Leg& leg = plan.robot.legs[0];
  w->task.start_time = 12 * plan.gait.dt;
  w->task.end_time = 27 * plan.gait.dt;
  const Eigen::Vector3d com(0.12, 0.0, 0.45);
  w->task.start_state.com = com;
  w->task.start_state.lin_mom = Eigen::Vector3d(9.0, 0.0, 0.0);
  w->task.start_state.ang_mom = Eigen::Vector3d::Zero();
  w->task.start_state.orientation = Eigen::Vector3d(0.0, pitch, 0.0);
  const double ahead = com.x() + leg.nominal.x() + leg.range.x() + beyond;
  w->task.stance_feet = {{0, Eigen::Vector3d(ahead, leg.nominal.y(), 0.0)}};
  w->task.elastic_start = elastic;
  return w;
}

SolverResult solved(const PlanningProblem& pp) {
  SolverOptions options;
  options.verbose = false;
  options.max_iterations = 300;
  return makeSolver("kleg-ipm")->solve(pp.problem, options);
}

/// The slack of leg 0's box row x on interval 0.
double firstSlack(const PlanningProblem& pp, const Eigen::VectorXd& x) {
  for (const StartSlackIndex& pair : pp.layout.start_slacks)
    if (pair.interval == 0 && pair.leg == 0 && pair.axis == 0) return x[pair.plus] + x[pair.minus];
  ADD_FAILURE() << "no slack on leg 0's row x of interval 0";
  return 0.0;
}

TEST(ElasticStart, EveryReachRowOfTheHeldRunHasASlackOfItsKnot) {
  const auto plan = scenarioFrom(trot("rigid_body"));
  const PlanningProblem pp = assemble(window(*plan, -0.05, true));
  const PlanningProblem plain = assemble(window(*plan, -0.05, false));
  EXPECT_TRUE(plain.layout.start_slacks.empty());
  ASSERT_EQ(pp.layout.start_slacks.size(), static_cast<std::size_t>(3 * kHeldIntervals));  // x, y, z per interval
  EXPECT_EQ(pp.problem.variableCount(), plain.problem.variableCount() + 6 * kHeldIntervals);
  EXPECT_EQ(pp.problem.constraintCount(), plain.problem.constraintCount());
  const StageMap& stages = pp.problem.stages();
  for (const StartSlackIndex& pair : pp.layout.start_slacks) {
    EXPECT_EQ(pair.leg, 0);
    EXPECT_LT(pair.interval, kHeldIntervals);
    for (int j : {pair.plus, pair.minus}) {
      EXPECT_EQ(pp.problem.variableLower()[j], 0.0);
      EXPECT_EQ(pp.problem.linearCost()[j], kStartSlackPenalty);
      EXPECT_EQ(stages.spans[static_cast<std::size_t>(j)].first, pair.interval);
      EXPECT_EQ(stages.spans[static_cast<std::size_t>(j)].last, pair.interval);
    }
  }
  // The slacks are part of the shape: a window of it with other data
  // updates them in place.
  EXPECT_NE(windowShape(*pp.scenario), windowShape(*plain.scenario));
  EXPECT_EQ(windowShape(*pp.scenario), windowShape(*window(*plan, 0.01, true)));
}

TEST(ElasticStart, AStanceFootOutsideItsBoxTakesItsDistanceAsSlack) {
  const auto plan = scenarioFrom(trot("rigid_body"));
  // Without slack no iterate meets the row the data fix.
  EXPECT_FALSE(solved(assemble(window(*plan, 0.004, false))).converged());

  const PlanningProblem pp = assemble(window(*plan, 0.004, true));
  const SolverResult result = solved(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  EXPECT_NEAR(firstSlack(pp, result.x), 0.004, 1e-6);  // the foot's distance outside its box
  const StartSlack slack = startSlackOf(pp.layout, result.x, 1e-6);
  EXPECT_GE(slack.rows, 1);
  EXPECT_NEAR(slack.largest, 0.004, 1e-6);
}

TEST(ElasticStart, AWindowThatMeetsItsBoxesKeepsItsOptimum) {
  const auto plan = scenarioFrom(trot("rigid_body"));
  const PlanningProblem pp = assemble(window(*plan, -0.05, true));
  const PlanningProblem plain = assemble(window(*plan, -0.05, false));
  const SolverResult a = solved(pp), b = solved(plain);
  ASSERT_TRUE(a.converged()) << a.brief();
  ASSERT_TRUE(b.converged()) << b.brief();
  EXPECT_EQ(startSlackOf(pp.layout, a.x, 1e-6).rows, 0);
  EXPECT_NEAR(a.objective, b.objective, 1e-5 * std::abs(b.objective));
  // The plain window's variables come first, in the same order.
  EXPECT_LT((a.x.head(b.x.size()) - b.x).lpNorm<Eigen::Infinity>(), 1e-4);
}

/// A box turned by the reference heading alone: the body cannot pitch it
/// away, and the window's rows stay hard.
TEST(ElasticStart, ACentroidalWindowHasNoSlacks) {
  const auto plan = scenarioFrom(trot("centroidal"));
  const PlanningProblem pp = assemble(window(*plan, -0.05, true));
  const PlanningProblem plain = assemble(window(*plan, -0.05, false));
  EXPECT_TRUE(pp.layout.start_slacks.empty());
  EXPECT_EQ(pp.problem.variableCount(), plain.problem.variableCount());
  EXPECT_EQ(pp.problem.linearCost().size(), 0);
}

/// The push's windows: a body pitched so far that a held foot stays out of
/// reach for several intervals, the body unable to turn back in time.
TEST(ElasticStart, APitchedBodyKeepsAHeldFootOutOfReachForSeveralIntervals) {
  const auto plan = scenarioFrom(trot("rigid_body"));
  EXPECT_FALSE(solved(assemble(window(*plan, -0.02, false, 0.3))).converged());

  const PlanningProblem pp = assemble(window(*plan, -0.02, true, 0.3));
  const SolverResult result = solved(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  int intervals_softened = 0;
  for (int i = 0; i < kHeldIntervals; ++i) {
    double used = 0.0;
    for (const StartSlackIndex& pair : pp.layout.start_slacks)
      if (pair.interval == i) used += result.x[pair.plus] + result.x[pair.minus];
    if (used > 1e-6) ++intervals_softened;
  }
  EXPECT_GE(intervals_softened, 2);
  // A row is outside its box on one side: the L1 slack takes only that one.
  for (const StartSlackIndex& pair : pp.layout.start_slacks)
    EXPECT_LT(std::min(result.x[pair.plus], result.x[pair.minus]), 1e-6);
}

}  // namespace
}  // namespace kleg::test
