/// What every solver adapter promises (SPEC section 4), checked for each one
/// built: a limit is reported as that limit, and rows no point satisfies are
/// never called solved.

#include <gtest/gtest.h>

#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

class SolverContract : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverContract, TwoIterationsAreReportedAsTheIterationLimit) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  SolverOptions options = quietOptions(pp);
  options.max_iterations = 2;
  const SolverResult result = makeSolver(GetParam())->solve(pp.problem, options);
  EXPECT_EQ(result.status, SolverStatus::kMaxIterations) << result.brief() << " | " << result.message;
  EXPECT_FALSE(result.converged());
  EXPECT_LE(result.iterations, 2);
  EXPECT_TRUE(result.usable());
}

TEST_P(SolverContract, AnExhaustedTimeLimitIsReportedAsSuch) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  SolverOptions options = quietOptions(pp);
  options.time_limit = 1e-9;
  const SolverResult result = makeSolver(GetParam())->solve(pp.problem, options);
  EXPECT_EQ(result.status, SolverStatus::kTimeLimit) << result.brief() << " | " << result.message;
  EXPECT_FALSE(result.converged());
  EXPECT_TRUE(result.usable());
}

TEST_P(SolverContract, ContradictoryRowsAreNeverReportedAsSolved) {
  const Problem problem = contradictoryProblem();
  SolverOptions options;
  options.verbose = false;
  const SolverResult result = makeSolver(GetParam())->solve(problem, options);
  EXPECT_FALSE(result.converged()) << result.brief();
  EXPECT_NE(result.status, SolverStatus::kAcceptable) << result.brief();
  EXPECT_GT(result.max_violation, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Built, SolverContract, ::testing::ValuesIn(solverNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace kleg::test
