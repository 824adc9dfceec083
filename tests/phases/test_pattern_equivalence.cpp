/// A generated gait is only a shorthand: the same gait written out as explicit
/// phases must assemble into the same problem, row for row and entry for
/// entry, and solve to the same optimum.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kleg/solvers/solver_registry.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

struct Pair {
  const char* name;
  std::string pattern;  ///< the gait section with `pattern`
  std::string phases;   ///< the same gait with `phases`
};

void PrintTo(const Pair& pair, std::ostream* os) { *os << pair.name; }

std::string gait(const std::string& body) { return "  dt: 0.05\n" + body; }

std::vector<Pair> pairs() {
  return {
      {"trot",
       gait("  pattern: {type: trot, cycles: 2, swing: 0.2, stance: 0.1}\n"),
       gait("  phases:\n"
            "    - {type: stance, duration: 0.2}\n"
            "    - {type: support, legs: [0, 3], duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: support, legs: [1, 2], duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: support, legs: [0, 3], duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: support, legs: [1, 2], duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: stance, duration: 0.2}\n")},
      {"wave",
       gait("  pattern: {type: wave, cycles: 1, swing: 0.2, stance: 0.1, settle: 0.1, order: [0, 3, 1, 2]}\n"),
       gait("  phases:\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: swing, leg: 0, duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: swing, leg: 3, duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: swing, leg: 1, duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: swing, leg: 2, duration: 0.2}\n"
            "    - {type: stance, duration: 0.1}\n"
            "    - {type: stance, duration: 0.1}\n")},
  };
}

class PatternEquivalence : public ::testing::TestWithParam<Pair> {};

std::vector<double> jacobianAt(const Problem& problem, const Eigen::VectorXd& x) {
  std::vector<double> values(static_cast<std::size_t>(problem.jacobianPattern().nonZeros()));
  EXPECT_TRUE(problem.jacobianValues(x.data(), values.data()).ok());
  return values;
}

double solvedObjective(const Problem& problem, const Scenario& scenario) {
  SolverOptions options = scenario.solver;
  options.verbose = false;
  const SolverResult result = makeSolver("ipopt")->solve(problem, options);
  EXPECT_TRUE(result.converged()) << result.brief();
  return result.objective;
}

TEST_P(PatternEquivalence, GeneratedAndExplicitPhasesAssembleTheSameProblem) {
  const PlanningProblem generated = problemFrom(quadrupedScenario(GetParam().pattern));
  const PlanningProblem written = problemFrom(quadrupedScenario(GetParam().phases));
  const Problem& a = generated.problem;
  const Problem& b = written.problem;

  ASSERT_EQ(a.variableCount(), b.variableCount());
  ASSERT_EQ(a.constraintCount(), b.constraintCount());
  EXPECT_EQ(generated.layout.spans.size(), written.layout.spans.size());
  EXPECT_EQ(a.variableLower(), b.variableLower());
  EXPECT_EQ(a.variableUpper(), b.variableUpper());
  EXPECT_EQ(a.constraintLower(), b.constraintLower());
  EXPECT_EQ(a.constraintUpper(), b.constraintUpper());
  EXPECT_EQ(a.initialGuess(), b.initialGuess());
  EXPECT_EQ(a.jacobianPattern().rows, b.jacobianPattern().rows);
  EXPECT_EQ(a.jacobianPattern().cols, b.jacobianPattern().cols);
  EXPECT_EQ(a.hessianPattern().rows, b.hessianPattern().rows);
  EXPECT_EQ(a.hessianPattern().cols, b.hessianPattern().cols);

  const Eigen::VectorXd& x0 = a.initialGuess();
  EXPECT_EQ(jacobianAt(a, x0), jacobianAt(b, x0));
  EXPECT_EQ(a.objective(x0.data()), b.objective(x0.data()));
  Eigen::VectorXd ga(a.constraintCount()), gb(b.constraintCount());
  ASSERT_TRUE(a.constraints(x0.data(), ga.data()).ok());
  ASSERT_TRUE(b.constraints(x0.data(), gb.data()).ok());
  EXPECT_EQ(ga, gb);

  const double solved_a = solvedObjective(a, *generated.scenario);
  const double solved_b = solvedObjective(b, *written.scenario);
  EXPECT_NEAR(solved_a, solved_b, 1e-12 * (1.0 + std::abs(solved_b)));
}

INSTANTIATE_TEST_SUITE_P(Gaits, PatternEquivalence, ::testing::ValuesIn(pairs()),
                         [](const ::testing::TestParamInfo<Pair>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace kleg::test
