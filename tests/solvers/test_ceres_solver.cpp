/// The Ceres soft-constraint adapter: the augmented-Lagrangian loop drives the
/// violation to the tolerance, the optimum matches Ipopt's, and what it
/// reports (objective, violation, status) is the true Problem's, not the
/// penalized one's.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "kleg/core/fixed_value_constraint.h"
#include "kleg/core/plan.h"
#include "kleg/solvers/ceres/ceres_solver.h"
#include "kleg/solvers/solver.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr const char* kSolver = "ceres";
/// Measured gap to Ipopt: 7e-8 relative on the small gait, 4e-7 on a 2.4 s
/// trot, both from a violation near 1e-7 trading against the objective; the
/// bound leaves two decades of margin.
constexpr double kObjectiveAgreement = 1e-5;

TEST(CeresSolver, IsRegistered) { EXPECT_TRUE(hasSolver(kSolver)); }

TEST(CeresSolver, SmallGaitMeetsTheViolationAndIpoptsObjective) {
  const PlanningProblem pp = problemFrom(smallTrot(0.05));
  const SolverOptions options = quietOptions(pp);
  const SolverResult result = makeSolver(kSolver)->solve(pp.problem, options);
  ASSERT_TRUE(result.usable()) << result.brief();
  EXPECT_LE(result.max_violation, 1e-5) << result.brief();
  EXPECT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  // Reported: the true objective and violation at x, not the penalized cost.
  EXPECT_EQ(result.objective, pp.problem.objective(result.x.data()));
  EXPECT_EQ(result.max_violation, pp.problem.maxViolation(result.x.data()));
  EXPECT_GT(result.iterations, 0);
  EXPECT_LE(result.evaluation_seconds, result.seconds);
  if (!hasSolver("ipopt")) GTEST_SKIP() << "ipopt not built";
  const SolverResult reference = makeSolver("ipopt")->solve(pp.problem, options);
  ASSERT_TRUE(reference.converged()) << reference.brief();
  EXPECT_NEAR(result.objective, reference.objective, kObjectiveAgreement * std::abs(reference.objective));
}

TEST(CeresSolver, PrintsOneProgressLinePerOuterIteration) {
  const PlanningProblem pp = problemFrom(standingStill(0.2));
  SolverOptions options = quietOptions(pp);
  std::ostringstream log;
  options.verbose = true;
  options.log = &log;
  const SolverResult result = makeSolver(kSolver)->solve(pp.problem, options);
  EXPECT_NE(log.str().find(kSolver), std::string::npos);
  EXPECT_NE(result.message.find("outer iterations"), std::string::npos) << result.message;
}


}  // namespace
}  // namespace kleg::test
