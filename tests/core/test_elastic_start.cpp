/// The elastic first knot of a receding window (core/problem/elastic_start.h):
/// a stance foot the start state puts outside its reach box leaves the
/// window without a solution until that row, fixed by the window's data, is
/// softened by its slack; a window whose data meets every box keeps the
/// assembled bounds, so its optimum does not move.

#include <gtest/gtest.h>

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

/// The window of `plan` from interval 12 (legs 0 and 3 down), 15 intervals
/// long, moving ahead at 0.3 m/s, with leg 0 standing `beyond` [m] ahead of
/// the front of its box (inside it where negative).
std::shared_ptr<const Scenario> window(const Scenario& plan, double beyond) {
  auto w = std::make_shared<Scenario>(plan);
  const Leg& leg = plan.robot.legs[0];
  w->task.start_time = 12 * plan.gait.dt;
  w->task.end_time = 27 * plan.gait.dt;
  const Eigen::Vector3d com(0.12, 0.0, 0.45);
  w->task.start_state.com = com;
  w->task.start_state.lin_mom = Eigen::Vector3d(9.0, 0.0, 0.0);
  w->task.start_state.ang_mom = Eigen::Vector3d::Zero();
  w->task.start_state.orientation = Eigen::Vector3d::Zero();
  const double ahead = com.x() + leg.nominal.x() + leg.range.x() + beyond;
  w->task.stance_feet = {{0, Eigen::Vector3d(ahead, leg.nominal.y(), 0.0)}};
  return w;
}

SolverResult solved(const PlanningProblem& pp) {
  SolverOptions options;
  options.verbose = false;
  options.max_iterations = 300;
  return makeSolver("kleg-ipm")->solve(pp.problem, options);
}

class ElasticStartByModel : public ::testing::TestWithParam<std::string> {};

TEST_P(ElasticStartByModel, AStanceFootOutsideItsBoxIsSoftenedByItsSlack) {
  const auto plan = scenarioFrom(trot(GetParam()));
  PlanningProblem pp = assemble(window(*plan, 0.004));
  const Eigen::VectorXd lower = pp.problem.constraintLower(), upper = pp.problem.constraintUpper();
  ElasticStart elastic(pp);
  EXPECT_EQ(elastic.rowCount(), 3);  // x, y and z of leg 0's box on interval 0
  // As assembled no iterate meets the row: the solve cannot converge.
  EXPECT_FALSE(solved(pp).converged());

  const StartSlack slack = elastic.apply(pp);
  EXPECT_EQ(slack.rows, 1);
  EXPECT_NEAR(slack.largest, 0.004, 1e-12);
  const SolverResult result = solved(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  // One bound moved, past the value the data gives, by the margin.
  int moved = 0;
  Eigen::VectorXd g(pp.problem.constraintCount());
  ASSERT_TRUE(pp.problem.constraints(result.x.data(), g.data()).ok());
  for (Eigen::Index r = 0; r < g.size(); ++r) {
    if (pp.problem.constraintUpper()[r] == upper[r] && pp.problem.constraintLower()[r] == lower[r]) continue;
    ++moved;
    EXPECT_EQ(pp.problem.constraintLower()[r], lower[r]);
    EXPECT_NEAR(g[r], upper[r] + 0.004, 1e-7);  // the solution's row is the data's
    EXPECT_NEAR(pp.problem.constraintUpper()[r], upper[r] + 0.004 + kElasticMargin, 1e-12);
  }
  EXPECT_EQ(moved, 1);

  // The next window of the shape meets its boxes: they are the boxes again.
  updateWindow(pp, window(*plan, -0.05));
  const StartSlack none = elastic.apply(pp);
  EXPECT_EQ(none.rows, 0);
  EXPECT_EQ(none.largest, 0.0);
  const PlanningProblem inside = assemble(window(*plan, -0.05));
  EXPECT_EQ(pp.problem.constraintLower(), inside.problem.constraintLower());
  EXPECT_EQ(pp.problem.constraintUpper(), inside.problem.constraintUpper());
}

TEST_P(ElasticStartByModel, AWindowThatMeetsItsBoxesSolvesAsAssembled) {
  const auto plan = scenarioFrom(trot(GetParam()));
  PlanningProblem pp = assemble(window(*plan, -0.05));
  const PlanningProblem fresh = assemble(window(*plan, -0.05));
  ElasticStart elastic(pp);
  EXPECT_EQ(elastic.apply(pp).rows, 0);
  EXPECT_EQ(pp.problem.constraintLower(), fresh.problem.constraintLower());
  EXPECT_EQ(pp.problem.constraintUpper(), fresh.problem.constraintUpper());
  const SolverResult a = solved(pp), b = solved(fresh);
  ASSERT_TRUE(a.converged());
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.objective, b.objective);
}

INSTANTIATE_TEST_SUITE_P(Models, ElasticStartByModel, ::testing::Values("centroidal", "rigid_body"));

}  // namespace
}  // namespace kleg::test
