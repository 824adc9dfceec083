/// The tail of a shifted start (replan/shifted_tail.h): on a rigid-body
/// window of examples/quadruped_mpc.yaml, the knot past the previous window
/// rolled out by the plan's dynamics meets the last interval's dynamics
/// rows, which the reference guess there misses by decimetres of momentum.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kleg/replan/shifted_tail.h"
#include "support/mpc_example.h"

namespace kleg::test {
namespace {

/// The largest residual of the dynamics rows (eqs (5)–(8)) of `problem` on
/// interval `interval` at x.
double dynamicsResidual(const Problem& problem, const Eigen::VectorXd& x, int interval) {
  Eigen::VectorXd g(problem.constraintCount());
  EXPECT_TRUE(problem.constraints(x.data(), g.data()).ok());
  double worst = 0.0;
  int rows = 0;
  for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b) {
    const ConstraintBlock& block = *problem.constraintBlocks()[b];
    if (block.name().find("dynamics") == std::string::npos) continue;
    for (int r = 0; r < block.rows(); ++r) {
      if (block.describeRow(r).interval != interval) continue;
      const int row = problem.constraintOffset(b) + r;
      worst = std::max(worst, std::abs(g[row] - problem.constraintLower()[row]));
      ++rows;
    }
  }
  EXPECT_EQ(rows, 12) << "the c, l, k and θ rows of the interval";
  return worst;
}

TEST(ShiftedTail, TheKnotPastThePreviousWindowMeetsTheLastIntervalsDynamics) {
  const MpcExample example = runMpcExample("model=rigid_body");
  const auto& s = example.scenario;
  const ClosedLoopRun& run = example.run;
  ASSERT_GT(run.ticks.size(), 42u);

  // Ticks 40 and 41 (before the push) solved again by a replanner of their own.
  Replanner replanner(s, example.loop.replan, example.options);
  const auto feetOf = [&](int k) {
    const int first = static_cast<int>(std::lround(run.ticks[static_cast<std::size_t>(k)].time / s->gait.dt));
    std::map<int, Eigen::Vector3d> feet;
    const TickRecord& before = run.ticks[static_cast<std::size_t>(k - 1)];
    for (std::size_t leg = 0; leg < before.input.contact.size(); ++leg)
      if (before.input.contact[leg] && replanner.inContact(first, static_cast<int>(leg)))
        feet[static_cast<int>(leg)] = before.input.foothold[leg];
    return std::make_pair(first, feet);
  };
  const auto [first0, feet0] = feetOf(40);
  const auto [first1, feet1] = feetOf(41);
  const WindowSolve previous = replanner.solve(first0, run.ticks[40].state, feet0);
  const WindowSolve next = replanner.solve(first1, run.ticks[41].state, feet1);
  ASSERT_TRUE(previous.result.converged());
  ASSERT_NE(previous.problem, next.problem) << "two shapes: the next solve has not moved the previous window's data";

  std::map<std::string, int> names;
  const ShiftMap map = shiftMap(*previous.problem, rowTags(previous.problem->problem, names), *next.problem,
                                rowTags(next.problem->problem, names), first1 - first0);
  Eigen::VectorXd x = shiftedX(map, previous.result.x, next.problem->problem);
  const int last = next.problem->layout.interval_count - 1;
  const double before = dynamicsResidual(next.problem->problem, x, last);
  rollOutShiftedTail(*s, Plant(*s), *next.problem, first1, map.variables, x);
  const double after = dynamicsResidual(next.problem->problem, x, last);
  EXPECT_GT(before, 1e-2);
  EXPECT_LT(after, 1e-10);
  // The rest of the window is the shift's: the interval before keeps the
  // previous solve's own residual.
  EXPECT_LT(dynamicsResidual(next.problem->problem, x, last - 1), 1e-6);
}

}  // namespace
}  // namespace kleg::test
