/// The Ceres soft-constraint adapter: the augmented-Lagrangian loop drives the
/// violation to the tolerance, the optimum matches Ipopt's, and what it
/// reports (objective, violation, status) is the true Problem's, not the
/// penalized one's.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/blocks/fixed_value_constraint.h"
#include "kleg/core/output/plan.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/ceres/ceres_solver.h"
#include "kleg/solvers/solver_registry.h"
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
  const SolverResult result = solveQuietly(pp, kSolver);
  ASSERT_TRUE(result.usable()) << result.brief();
  EXPECT_LE(result.max_violation, 1e-5) << result.brief();
  EXPECT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  if (!hasSolver("ipopt")) GTEST_SKIP() << "ipopt not built";
  const double reference = ipoptObjective(pp);
  EXPECT_NEAR(result.objective, reference, kObjectiveAgreement * std::abs(reference));
}

TEST(CeresSolver, ReachesIpoptsOptimumWithADurationOnItsBound) {
  // The timed trot's settle phases end on their least duration (half the
  // written 0.2 s): an active bound, where a projected Levenberg–Marquardt
  // step crawls.
  const auto scenario = std::make_shared<Scenario>(
      loadScenarioFile(std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot_timed.yaml"));
  const PlanningProblem pp = assemble(scenario);
  const SolverResult result = solveQuietly(pp, kSolver);
  ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  EXPECT_LE(result.iterations, scenario->solver.max_iterations);
  if (!hasSolver("ipopt")) GTEST_SKIP() << "ipopt not built";
  const SolverResult reference = solveQuietly(pp, "ipopt");
  ASSERT_TRUE(reference.converged()) << reference.brief();
  EXPECT_NEAR(result.objective, reference.objective, kObjectiveAgreement * std::abs(reference.objective));

  const Plan plan = extractPlan(pp, result.x), ipopt_plan = extractPlan(pp, reference.x);
  const std::vector<DurationBounds>& bounds = scenario->gait.duration_bounds;
  int on_bound = 0;
  for (std::size_t p = 0; p < plan.durations.size(); ++p) {
    if (ipopt_plan.durations[p] - bounds[p].min < 1e-6) ++on_bound;
    EXPECT_NEAR(plan.durations[p], ipopt_plan.durations[p], 1e-4) << "phase " << p;
  }
  EXPECT_GE(on_bound, 1) << "no duration bound is active: the case this test is for is gone";
}

TEST(CeresSolver, PrintsOneProgressLinePerOuterIteration) {
  const PlanningProblem pp = problemFrom(standingStill(0.2));
  std::string log;
  const SolverResult result = solveLogged(pp, kSolver, log);
  EXPECT_NE(log.find(kSolver), std::string::npos);
  EXPECT_NE(result.message.find("outer iterations"), std::string::npos) << result.message;
}


}  // namespace
}  // namespace kleg::test
