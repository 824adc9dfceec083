/// kleg-ipm on optimized phase durations: each d_p belongs to the stages of
/// its phase and the one row Σ d_p = T joins them, so the factorization stays
/// a chain of one front per knot, each wider by at most the number of
/// phases, and the solver reaches Ipopt's optimum.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kleg/solvers/ipm/staged_kkt.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

std::string trot(const std::string& timing) {
  return quadrupedScenario(
      "  dt: 0.05\n"
      "  pattern: {type: trot, cycles: 3, swing: 0.2, stance: 0.0, settle: 0.2}\n" + timing,
      "[0.6, 0.0]");
}

StagedKkt analysed(const Problem& problem) {
  return StagedKkt(problem, std::vector<char>(static_cast<std::size_t>(problem.variableCount()), 0));
}

TEST(IpmDurations, TheChainKeepsOneFrontPerKnotWiderByAtMostThePhases) {
  const PlanningProblem fixed = problemFrom(trot("")), timed = problemFrom(trot("  optimize_durations: {}\n"));
  const int phases = static_cast<int>(timed.layout.spans.size());
  const StagedKkt a = analysed(fixed.problem), b = analysed(timed.problem);
  EXPECT_EQ(b.frontCount(), timed.layout.knot_count);
  EXPECT_GT(b.widestFront(), a.widestFront());
  EXPECT_LE(b.widestFront(), a.widestFront() + phases);
  EXPECT_LE(b.couplingCount(), a.couplingCount() + phases);
}

TEST(IpmDurations, ReachesIpoptsOptimumWithOptimizedDurations) {
  const PlanningProblem pp = problemFrom(trot("  optimize_durations: {}\n"));
  const SolverResult ipm = solveQuietly(pp, "kleg-ipm");
  ASSERT_TRUE(ipm.converged()) << ipm.brief();
  EXPECT_NEAR(ipm.objective, ipoptObjective(pp), 1e-6 * std::abs(ipm.objective));
  EXPECT_LE(ipm.iterations, 40);
}

}  // namespace
}  // namespace kleg::test
