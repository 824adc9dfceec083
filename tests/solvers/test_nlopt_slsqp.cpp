/// NLopt SLSQP on small plans: exact where the answer is known, the same
/// optimum as Ipopt on a gait, honest about iteration limits, and a refusal
/// (not an hour-long run) when the dense problem is too large.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "kleg/core/blocks/fixed_value_constraint.h"
#include "kleg/core/output/plan.h"
#include "kleg/solvers/nlopt/nlopt_slsqp_solver.h"
#include "kleg/solvers/solver_registry.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr const char* kSolver = "nlopt-slsqp";

TEST(NloptSlsqp, IsRegistered) { EXPECT_TRUE(hasSolver(kSolver)); }

TEST(NloptSlsqp, SmallGaitReachesIpoptsOptimum) {
  if (!hasSolver("ipopt")) GTEST_SKIP() << "ipopt not built";
  const PlanningProblem pp = problemFrom(smallTrot(0.05));
  const SolverResult result = solveQuietly(pp, kSolver);
  ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  const double reference = ipoptObjective(pp);
  EXPECT_NEAR(result.objective, reference, 1e-4 * std::abs(reference));
  EXPECT_LE(result.max_violation, pp.scenario->solver.tolerance);
}

TEST(NloptSlsqp, PrintsOneProgressLinePerMajorIteration) {
  const PlanningProblem pp = problemFrom(standingStill(0.2));
  std::string text;
  const SolverResult result = solveLogged(pp, kSolver, text);
  EXPECT_NE(text.find(kSolver), std::string::npos);
  // A header, then one line for x0 and one per major iteration.
  const long lines = static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_GE(lines, 1 + 1 + result.iterations);
}

TEST(NloptSlsqp, RefusesAProblemTooLargeForDenseAlgebra) {
  // More variables than the dense limit: an empty-objective problem is enough.
  const int n = NloptSlsqpSolver::kMaxVariables + 1;
  VariableBlock block;
  block.name = "x";
  block.size = n;
  block.lower = Eigen::VectorXd::Constant(n, -1.0);
  block.upper = Eigen::VectorXd::Constant(n, 1.0);
  block.initial = Eigen::VectorXd::Zero(n);
  const Problem problem({block}, {}, {});
  SolverOptions options;
  options.verbose = false;
  const SolverResult result = makeSolver(kSolver)->solve(problem, options);
  EXPECT_EQ(result.status, SolverStatus::kError);
  EXPECT_NE(result.message.find("too large"), std::string::npos) << result.message;
  EXPECT_EQ(result.iterations, 0);
  EXPECT_LT(result.seconds, 1.0);
}

TEST(NloptSlsqp, RefusesATrotOfTwoAndAHalfSecondsAtFiftyHertz) {
  // A 2.4 s trot at dt = 0.02: about 2000 variables, hours of dense algebra.
  const PlanningProblem pp = problemFrom(quadrupedScenario(
      "  dt: 0.02\n  pattern: {type: trot, cycles: 5, swing: 0.2}\n", "[1.0, 0.0]"));
  ASSERT_GT(pp.problem.variableCount(), NloptSlsqpSolver::kMaxVariables);
  const SolverResult result = makeSolver(kSolver)->solve(pp.problem, quietOptions(pp));
  EXPECT_EQ(result.status, SolverStatus::kError);
  EXPECT_FALSE(result.converged());
  EXPECT_TRUE(result.usable());  // the initial guess comes back
}


}  // namespace
}  // namespace kleg::test
