/// kleg-ipm counts its factorizations and solves and their floating-point
/// operations from the fronts' sizes (core/solve/linear_algebra_count.h), as
/// kleg_bench prints them: the counts match the method's iterations, a
/// one-front problem's flops are those of a dense Cholesky factorization
/// and its two triangular solves, and the other solvers count nothing.

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/nlp/quadratic_cost.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/solvers/ipm/front_layout.h"
#include "kleg/solvers/solver_registry.h"
#include "support/boxed_variables.h"
#include "kleg/phases/scenario_loader.h"

namespace kleg::test {
namespace {

SolverOptions quiet() {
  SolverOptions options;
  options.verbose = false;
  options.tolerance = 1e-8;
  return options;
}

TEST(IpmLinearAlgebraCount, AFrontCostsADenseCholeskyAndItsTwoTriangularSolves) {
  // p pivots: p³/6 multiply-adds, and the r handed rows p²r/2 + r²p/2 more;
  // a solve p² (forward and backward), and 2pr for the handed rows.
  EXPECT_DOUBLE_EQ(frontCost(6, 0), 36.0);
  EXPECT_DOUBLE_EQ(frontCost(6, 2), 36.0 + 36.0 + 12.0);
  EXPECT_DOUBLE_EQ(frontSolveCost(6, 0), 36.0);
  EXPECT_DOUBLE_EQ(frontSolveCost(6, 2), 36.0 + 24.0);
}

TEST(IpmLinearAlgebraCount, OneFrontOfBoundsAloneCountsItsCholeskyAndSolves) {
  // ½ Σ (x_j − t_j)² + ½ (Σ x_j − 1)² in [0, 1]⁶: the sum joins every
  // variable, so the one stage is one dense front of 6 pivots.
  constexpr int n = 6;
  VariableBlock x = boxedVariables("x", n);
  x.lower.setZero(), x.upper.setOnes(), x.initial.setConstant(0.5);
  const std::vector<double> targets{-0.5, 0.3, 0.8, 1.7, 0.1, 0.6};
  QuadraticCost pull{"pull", CostTerm::kOther, 1.0, {}, {}};
  pull.addTracking(0, targets.data(), n);
  QuadraticCost sum{"sum", CostTerm::kOther, 1.0, {}, {1.0}};
  for (int j = 0; j < n; ++j) sum.coefficients.push_back({0, j, 1.0});
  const Problem problem({x}, {}, {pull, sum});
  const SolverResult result = makeSolver("kleg-ipm")->solve(problem, quiet());
  ASSERT_TRUE(result.converged()) << result.brief();
  const LinearAlgebraCount& count = result.linear_algebra;
  EXPECT_EQ(count.failed_factorizations, 0) << "a convex quadratic needs no inertia correction";
  EXPECT_GE(count.factorizations, result.iterations);
  EXPECT_LE(count.factorizations, result.iterations + 1);
  EXPECT_GE(count.solves, 2 * count.factorizations - 1) << "Mehrotra's predictor and the corrector";
  EXPECT_DOUBLE_EQ(count.factor_flops, count.factorizations * 2.0 * n * n * n / 6.0);
  EXPECT_DOUBLE_EQ(count.solve_flops, count.solves * 2.0 * n * n);
}

TEST(IpmLinearAlgebraCount, TheTrotCountsEveryIterationsFactorizationAndIpoptCountsNone) {
  PlanningProblem pp = assemble(std::make_shared<const Scenario>(
      loadScenarioFile(std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml")));
  const SolverResult ipm = makeSolver("kleg-ipm")->solve(pp.problem, quiet());
  ASSERT_TRUE(ipm.converged()) << ipm.brief();
  const LinearAlgebraCount& count = ipm.linear_algebra;
  EXPECT_GE(count.factorizations, ipm.iterations);
  EXPECT_GE(count.solves, count.factorizations);
  // Every factorization of one problem costs the same: a whole multiple.
  ASSERT_GT(count.factor_flops, 0.0);
  const double each = count.factor_flops / count.factorizations;
  EXPECT_GT(each, 1e5) << "121 fronts some 40 wide";
  if (const auto ipopt = makeSolver("ipopt")) {
    const SolverResult other = ipopt->solve(pp.problem, quiet());
    EXPECT_EQ(other.linear_algebra.factorizations, 0);
    EXPECT_EQ(other.linear_algebra.flops(), 0.0);
  }
}

}  // namespace
}  // namespace kleg::test
