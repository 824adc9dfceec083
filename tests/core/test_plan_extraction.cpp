/// Reading a plan out of x and rendering its files costs work in proportion
/// to the problem size, never to the distances in the plan: an unconverged
/// plan that ends far from home (swing steps of 10⁵ m and more) is written as
/// fast as one at home.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "kleg/core/output/plan.h"
#include "kleg/core/output/solution_writer.h"
#include "kleg/core/solve/solver_result.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

/// [s] the 1 s trot renders in milliseconds; minutes before the bound.
constexpr double kPromptOutputs = 1.0;

/// Renders the trot with every other foothold of each leg moved `step` along
/// x, as an unconverged solve far from home leaves them: swing steps of `step`.
double renderSeconds(double step) {
  const PlanningProblem pp = problemFrom(quadrupedScenario(
      "  dt: 0.05\n  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}\n"));
  SolverResult result;
  result.solver = "none";
  result.x = pp.problem.initialGuess();
  // Runs are ordered by leg, then time: consecutive runs of a leg alternate.
  for (std::size_t r = 0; r < pp.layout.foothold.size(); ++r)
    if (r % 2 == 1) result.x[pp.layout.foothold[r]] += step;
  const auto start = std::chrono::steady_clock::now();
  const Plan plan = extractPlan(pp, result.x);
  const std::string json = solutionJson(pp, plan, result, 0.0);
  const std::string csv = trajectoryCsv(pp, plan);
  EXPECT_FALSE(json.empty());
  EXPECT_FALSE(csv.empty());
  for (const auto& row : plan.foot)
    for (const auto& p : row) EXPECT_TRUE(std::isfinite(p.z())) << step;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(PlanExtraction, FarGoalRendersPromptly) {
  for (double step : {1.0e6, 1.0e8, 1.0e10}) {
    SCOPED_TRACE(step);
    EXPECT_LT(renderSeconds(step), kPromptOutputs);
  }
}

}  // namespace
}  // namespace kleg::test
