/// What every solver adapter promises, checked for each one
/// built: standing still is solved exactly, the figures reported are the
/// Problem's own at the returned x, a limit is reported as that limit, rows
/// no point satisfies are never called solved, options that do not validate
/// are refused, and an evaluation that fails ends the solve as an error
/// instead of escaping it.

#include <gtest/gtest.h>

#include <string>

#include "kleg/core/output/plan.h"
#include "support/faulty_block.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

class SolverContract : public ::testing::TestWithParam<std::string> {};

TEST_P(SolverContract, StandingStillCarriesTheWeightEquallyWithZeroMomenta) {
  const PlanningProblem pp = problemFrom(standingStill(0.2));
  const SolverResult result = solveQuietly(pp, GetParam());
  ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  EXPECT_LE(result.max_violation, pp.scenario->solver.tolerance);
  const Plan plan = extractPlan(pp, result.x);
  const double weight_share = pp.scenario->robot.mass * pp.scenario->environment.gravity / 4.0;
  for (const auto& forces : plan.force)
    for (const Eigen::Vector3d& F : forces) EXPECT_NEAR(F.z(), weight_share, 1e-3 * weight_share);
  for (std::size_t i = 0; i < plan.time.size(); ++i) {
    EXPECT_LT(plan.lin_mom[i].norm(), 1e-5);
    EXPECT_LT(plan.ang_mom[i].norm(), 1e-5);
  }
}

TEST_P(SolverContract, ReportsTheProblemsOwnFiguresAtItsSolution) {
  // Not a penalized cost or a scaled violation: what Problem says at x.
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  std::string log;
  const SolverResult result = solveLogged(pp, GetParam(), log);
  ASSERT_TRUE(result.usable()) << result.brief();
  EXPECT_EQ(result.objective, pp.problem.objective(result.x.data()));
  EXPECT_EQ(result.max_violation, pp.problem.maxViolation(result.x.data()));
  EXPECT_GT(result.iterations, 0);
  EXPECT_GT(result.evaluation_seconds, 0.0);
  EXPECT_LE(result.evaluation_seconds, result.seconds);
  EXPECT_NE(log.find(GetParam()), std::string::npos) << "progress lines name the solver";
}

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

TEST_P(SolverContract, FixedScalarsKeepTheirValueBesideFreeOnesAndInBlocksOfTheirOwn) {
  const Problem problem = partlyFixedProblem();
  SolverOptions options;
  options.verbose = false;
  const SolverResult result = makeSolver(GetParam())->solve(problem, options);
  ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  EXPECT_EQ(result.x[1], 2.0);
  EXPECT_EQ(result.x[3], 3.0);
  EXPECT_NEAR(result.x[0], 0.5, 1e-5);
  EXPECT_NEAR(result.x[2], -1.5, 1e-5);
  EXPECT_NEAR(result.objective, 4.75, 1e-5);
}

TEST_P(SolverContract, InvalidOptionsAreRefusedWithTheirOwnReason) {
  const Problem problem = contradictoryProblem();
  SolverOptions valid;
  valid.verbose = false;
  SolverOptions no_iterations = valid, negative_tolerance = valid, below_floor = valid, no_time = valid,
                unnamed = valid;
  no_iterations.max_iterations = 0;
  negative_tolerance.tolerance = -1e-6;
  below_floor.tolerance = 0.99 * SolverOptions::kMinTolerance;
  no_time.time_limit = 0.0;
  unnamed.name.clear();
  for (const SolverOptions& options : {no_iterations, negative_tolerance, below_floor, no_time, unnamed}) {
    const std::string reason = options.validate();
    ASSERT_FALSE(reason.empty());
    SCOPED_TRACE(reason);
    const SolverResult result = makeSolver(GetParam())->solve(problem, options);
    EXPECT_EQ(result.status, SolverStatus::kError) << result.brief();
    EXPECT_EQ(result.message, reason);
    EXPECT_EQ(result.iterations, 0);
    EXPECT_EQ(result.x, problem.initialGuess());
    EXPECT_EQ(result.solver, GetParam());
  }
}

TEST_P(SolverContract, AFailedEvaluationEndsTheSolveAsAnErrorThatSaysSo) {
  // The block breaks once x_0 passes 0.5 on the way from 0 to 1, or (at −1)
  // already at the initial guess; nothing may escape the backend's C code.
  using Fault = FaultyBlock::Fault;
  using Where = FaultyBlock::Where;
  struct Case {
    Fault fault;
    Where where;
    double threshold;
    const char* says;
  };
  const Case cases[] = {
      {Fault::kThrow, Where::kValues, 0.5, "the values of block 'faulty' threw"},
      {Fault::kNaN, Where::kValues, 0.5, "row 0 of block 'faulty' is NaN"},
      {Fault::kThrow, Where::kJacobian, 0.5, "the Jacobian of block 'faulty' threw"},
      {Fault::kThrow, Where::kValues, -1.0, "the values of block 'faulty' threw"},
  };
  SolverOptions options;
  options.verbose = false;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.says + std::string(" past x_0 = ") + std::to_string(c.threshold));
    const Problem problem = faultyProblem(c.fault, c.where, c.threshold);
    SolverResult result;
    EXPECT_NO_THROW(result = makeSolver(GetParam())->solve(problem, options));
    EXPECT_EQ(result.status, SolverStatus::kError) << result.brief() << " | " << result.message;
    EXPECT_NE(result.message.find("evaluation failed: " + std::string(c.says)), std::string::npos) << result.message;
    EXPECT_EQ(result.solver, GetParam());
    EXPECT_EQ(result.x.size(), 2);
  }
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
