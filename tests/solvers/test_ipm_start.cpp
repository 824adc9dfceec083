/// kleg-ipm's cold start takes the Problem's guess of the row multipliers
/// (Problem::initialMultipliers): on a row its guess holds at the bound, a
/// multiplier far from μ/slack makes the steps ask the slack to move by far
/// more than its gap, and the fraction to the boundary cuts them.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/nlp/quadratic_cost.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/iteration_trace.h"
#include "support/boxed_variables.h"
#include "support/polynomial_rows.h"
#include "support/traced_ipm.h"

namespace kleg::test {
namespace {

/// min ½ w (x − 2)² s.t. x ≤ 1, from x = 1: the row holds at the optimum
/// with the multiplier y = w (the Lagrangian f + y g).
constexpr double kWeight = 100.0;

Problem pressedRow() {
  VariableBlock x = boxedVariables("x", 1);
  x.initial[0] = 1.0;
  RowWriter rows;
  rows({{0, 0, 1.0, 0.0}}, -std::numeric_limits<double>::infinity(), 1.0);
  std::vector<std::unique_ptr<ConstraintBlock>> blocks;
  blocks.push_back(std::make_unique<PolynomialRows>(rows.terms, rows.bounds));
  QuadraticCost cost{"pull", CostTerm::kOther, kWeight, {}, {}};
  const double target = 2.0;
  cost.addTracking(0, &target, 1);
  return Problem({x}, std::move(blocks), {cost});
}

TEST(IpmStart, TheProblemsMultiplierGuessLetsTheFirstStepReachTheBound) {
  Problem without = pressedRow();
  Problem with = pressedRow();
  with.setInitialMultipliers(Eigen::VectorXd::Constant(1, kWeight));
  const TracedSolve cold = solveTraced(without), guessed = solveTraced(with);
  for (const TracedSolve* run : {&cold, &guessed}) {
    ASSERT_EQ(run->end.status, SolverStatus::kConverged) << run->end.message;
    EXPECT_NEAR(run->end.x[0], 1.0, 1e-7);
    ASSERT_FALSE(run->trace.empty());
  }
  // From v = μ/slack = 1 the slack is asked to move by many times its gap
  // on the way (a step cut below 0.1; measured: 6·10⁻⁶ at iteration 1, 4
  // iterations); from the guess y = w the first step is taken whole.
  double shortest = 1.0;
  for (const IterationRecord& r : cold.trace) shortest = std::min(shortest, r.alpha);
  EXPECT_LT(shortest, 0.1);
  EXPECT_GT(guessed.trace.front().alpha, 0.9);
  EXPECT_LT(guessed.trace.size(), cold.trace.size());
}

TEST(IpmStart, WithoutAGuessTheMultipliersStartAtZero) {
  const Problem problem = pressedRow();
  ASSERT_EQ(problem.initialMultipliers().size(), 1);
  EXPECT_EQ(problem.initialMultipliers()[0], 0.0);
}

}  // namespace
}  // namespace kleg::test
