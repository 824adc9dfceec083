/// The assembled problem as a solver gets it, end to end on one scenario with
/// every kind of block: the whole Jacobian, the objective gradient and the
/// Hessian of the Lagrangian against central differences at random points.
/// Each block alone, in all its variants, is checked by test_blocks.cpp.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "support/derivative_check.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

/// Rough ground with a force limit (five friction rows), a heading, a push and
/// a flight, planned by the terrain pass (foothold regions, a corridor around
/// the no-go circle).
std::string everyBlock() {
  return quadrupedRobot(30.0, "  max_normal_force: 400\n") +
         "environment: {terrain: {type: rough, amplitude: 0.02, wavelength: 0.6, seed: 3}, friction: 0.5,\n"
         "  no_go: [{circle: [0.6, 0.75, 0.1]}], external_force: {force: [5, -3, 0], start: 0.1, duration: 0.3}}\n"
         "task: {start: [0, 0], goal: [0.4, 0.1]}\n"
         "planner: {enabled: true, time_limit: 2.0}\n"
         "gait:\n  dt: 0.1\n  phases:\n"
         "    - {type: stance, duration: 0.2}\n"
         "    - {type: support, legs: [0, 3], duration: 0.2}\n"
         "    - {type: swing, leg: 1, duration: 0.2}\n"
         "    - {type: flight, duration: 0.1}\n"
         "    - {type: stance, duration: 0.2}\n";
}

/// The initial guess moved by a random amount: forces and footholds off their
/// nominal values so that every bilinear and terrain term is exercised.
Eigen::VectorXd randomPoint(const Problem& problem, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = problem.initialGuess();
  for (const VariableBlock& block : problem.variableBlocks()) {
    const double scale = block.name.rfind("force", 0) == 0 ? 20.0 : 0.05;
    for (int j = 0; j < block.size; ++j) x[block.offset + j] += scale * u(rng);
  }
  return x;
}

TEST(AssembledProblem, JacobianGradientAndLagrangianHessianMatchCentralDifferences) {
  const PlanningProblem pp = problemFrom(everyBlock());
  const Problem& problem = pp.problem;
  std::set<std::string> blocks;
  for (const auto& block : problem.constraintBlocks()) blocks.insert(block->name());
  EXPECT_EQ(blocks, (std::set<std::string>{"com corridor", "dynamics", "final state", "foothold regions", "friction",
                                           "initial state", "reachability", "terrain contact"}));

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd x = randomPoint(problem, rng);
    Eigen::VectorXd lambda(problem.constraintCount());
    for (int r = 0; r < lambda.size(); ++r) lambda[r] = unit(rng);
    expectDerivativesMatchCentralDifferences(problem, x, 0.7, lambda, kStep, kTolerance);
  }
}

}  // namespace
}  // namespace kleg::test
