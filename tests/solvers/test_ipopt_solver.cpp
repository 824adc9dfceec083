/// The Ipopt adapter: exact and limited-memory Hessians reach the same
/// optimum, and every way a solve can end is reported as it is.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

TEST(IpoptSolver, LimitedMemoryApproachesTheExactOptimumAndSaysWhetherItGotThere) {
  // Quasi-Newton is slow on these problems (force weights 1e-4 against
  // momentum weights 1 make them ill-conditioned): it must head for the same
  // optimum and report honestly where it stopped.
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  SolverOptions options = quietOptions(pp);
  const SolverResult exact = makeSolver("ipopt")->solve(pp.problem, options);
  options.limited_memory = true;
  options.max_iterations = 400;
  const SolverResult quasi = makeSolver("ipopt")->solve(pp.problem, options);
  ASSERT_TRUE(exact.converged()) << exact.brief();
  EXPECT_LT(exact.iterations, 30);
  EXPECT_LE(quasi.max_violation, 1e-5) << quasi.brief();
  EXPECT_NEAR(quasi.objective, exact.objective, 1e-2 * exact.objective) << quasi.brief();
  if (quasi.converged()) {
    EXPECT_NEAR(quasi.objective, exact.objective, 1e-5 * exact.objective);
  } else {
    EXPECT_EQ(quasi.status, SolverStatus::kMaxIterations) << quasi.brief();
  }
}

TEST(IpoptSolver, PrintsOneProgressLinePerIteration) {
  const PlanningProblem pp = problemFrom(standingStill());
  std::string log;
  const SolverResult result = solveLogged(pp, "ipopt", log);
  ASSERT_TRUE(result.converged());
  int lines = 0;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) lines += line.find("iter") == std::string::npos;
  EXPECT_EQ(lines, result.iterations + 1);  // iteration 0 is the initial point
}

TEST(IpoptSolver, AConvergedStatusMeansTheToleranceHolds) {
  EXPECT_EQ(confirmConvergence(SolverStatus::kConverged, 1e-7, 1e-6), SolverStatus::kConverged);
  EXPECT_EQ(confirmConvergence(SolverStatus::kConverged, 1e-5, 1e-6), SolverStatus::kAcceptable);
  EXPECT_EQ(confirmConvergence(SolverStatus::kMaxIterations, 0.0, 1e-6), SolverStatus::kMaxIterations);
}

/// Ipopt reads ./ipopt.opt unless told otherwise; a plan must not depend on
/// the folder it is run from.
TEST(IpoptSolver, IgnoresAnOptionsFileInTheCurrentFolder) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  const SolverOptions options = quietOptions(pp);
  const SolverResult here = makeSolver("ipopt")->solve(pp.problem, options);
  ASSERT_TRUE(here.converged()) << here.brief();
  ASSERT_GT(here.iterations, 1);

  const std::filesystem::path before = std::filesystem::current_path();
  std::string folder = (std::filesystem::temp_directory_path() / "kleg_ipopt_opt.XXXXXX").string();
  ASSERT_NE(::mkdtemp(folder.data()), nullptr);
  std::ofstream(std::filesystem::path(folder) / "ipopt.opt") << "max_iter 1\ntol 1e-1\n";
  std::filesystem::current_path(folder);
  const SolverResult there = makeSolver("ipopt")->solve(pp.problem, options);
  std::filesystem::current_path(before);
  std::filesystem::remove_all(folder);
  EXPECT_EQ(there.status, here.status) << there.brief();
  EXPECT_EQ(there.iterations, here.iterations);
  EXPECT_DOUBLE_EQ(there.objective, here.objective);
}

}  // namespace
}  // namespace kleg::test
