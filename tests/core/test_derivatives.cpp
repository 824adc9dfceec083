/// Every derivative the solvers get — objective gradient and Hessian, each
/// constraint block's Jacobian and Hessian, and the assembled matrices — is
/// checked against central finite differences at random points.

#include <gtest/gtest.h>

#include <random>

#include "support/derivative_check.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

struct Case {
  const char* name;
  std::string yaml;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  const std::string trot_phases =
      "  dt: 0.1\n  phases:\n"
      "    - {type: stance, duration: 0.2}\n"
      "    - {type: support, legs: [0, 3], duration: 0.2}\n"
      "    - {type: swing, leg: 1, duration: 0.2}\n"
      "    - {type: flight, duration: 0.1}\n"
      "    - {type: stance, duration: 0.2}\n";
  return {
      {"flat_with_force_limit", quadrupedRobot(30.0, "  max_normal_force: 400\n") +
                                    "task: {start: [0, 0], goal: [0.3, 0.1], yaw: 0.3}\ngait:\n" + trot_phases},
      {"slope_in_heading", quadrupedRobot() +
                               "environment: {terrain: {type: slope, x: 0.1, grade: 0.2}, friction: 0.5}\n"
                               "task: {start: [0, 0], goal: [0.4, 0.0], yaw: 0.4}\ngait:\n" + trot_phases},
      {"rough_ground", quadrupedRobot() +
                           "environment: {terrain: {type: rough, amplitude: 0.03, wavelength: 0.4, seed: 3}}\n"
                           "task: {start: [0, 0], goal: [0.3, 0.2]}\ngait:\n" + trot_phases},
      {"gap_with_terrain_pass", quadrupedRobot() +
                                    "environment: {terrain: {type: gap, x: 0.3, width: 0.1}}\n"
                                    "task: {start: [0, 0], goal: [0.4, 0.0]}\n"
                                    "planner: {enabled: true}\ngait:\n" + trot_phases},
      {"no_go_with_terrain_pass",
       quadrupedRobot() +
           "environment: {terrain: {type: step, x: 0.3, height: 0.05}, no_go: [{circle: [0.6, 0.75, 0.1]}, "
           "{polygon: [[-0.2, -0.6], [0.4, -0.6], [0.1, -0.9]]}]}\n"
           "task: {start: [0, 0], goal: [0.4, 0.1]}\n"
           "planner: {enabled: true}\ngait:\n" + trot_phases},
      {"hopper_pushed",
       "robot:\n  mass: 5\n  nominal_height: 0.3\n  legs:\n    - {name: foot, nominal: [0, 0, -0.3], range: [0.1, 0.1, 0.1]}\n"
       "environment: {external_force: {force: [5, -3, 0], start: 0.1, duration: 0.2}}\n"
       "task: {start: [0, 0], goal: [0.1, 0]}\n"
       "gait:\n  dt: 0.05\n  phases:\n    - {type: stance, duration: 0.2}\n    - {type: flight, duration: 0.1}\n"
       "    - {type: stance, duration: 0.2}\n"},
  };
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

Eigen::VectorXd randomMultipliers(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = u(rng);
  return v;
}

class Derivatives : public ::testing::TestWithParam<Case> {};

TEST_P(Derivatives, EveryConstraintBlockJacobianAndHessianMatchFiniteDifferences) {
  const PlanningProblem pp = problemFrom(GetParam().yaml);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = randomPoint(pp.problem, rng);
    for (const auto& block : pp.problem.constraintBlocks()) {
      SCOPED_TRACE(block->name());
      EXPECT_LT(relativeError(blockJacobian(*block, x), numericJacobian(*block, x, kStep)), kTolerance);
      const Eigen::VectorXd lambda = randomMultipliers(block->rows(), rng);
      const Eigen::MatrixXd analytic = blockHessian(*block, x, lambda);
      EXPECT_LT(relativeError(analytic, numericHessian(*block, x, lambda, kStep)), kTolerance);
      EXPECT_LT((analytic - analytic.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST_P(Derivatives, ObjectiveGradientAndHessianMatchFiniteDifferences) {
  const PlanningProblem pp = problemFrom(GetParam().yaml);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = randomPoint(pp.problem, rng);
    Eigen::VectorXd gradient(x.size());
    ASSERT_TRUE(pp.problem.objectiveGradient(x.data(), gradient.data()).ok());
    EXPECT_LT(relativeError(gradient, numericGradient(pp.problem, x, 1e-4)), kTolerance);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(pp.problem.constraintCount());
    EXPECT_LT(relativeError(problemHessian(pp.problem, x, 1.0, zero), numericObjectiveHessian(pp.problem, x, kStep)),
              kTolerance);
  }
}

TEST_P(Derivatives, AssembledMatricesAreTheSumOfTheirBlocks) {
  const PlanningProblem pp = problemFrom(GetParam().yaml);
  std::mt19937 rng(13);
  const Eigen::VectorXd x = randomPoint(pp.problem, rng);
  const Problem& problem = pp.problem;
  const Eigen::VectorXd lambda = randomMultipliers(problem.constraintCount(), rng);
  const double sigma = 0.7;

  Eigen::MatrixXd stacked(problem.constraintCount(), problem.variableCount());
  Eigen::MatrixXd hessian = sigma * numericObjectiveHessian(problem, x, kStep);
  for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b) {
    const ConstraintBlock& block = *problem.constraintBlocks()[b];
    stacked.middleRows(problem.constraintOffset(b), block.rows()) = blockJacobian(block, x);
    hessian += blockHessian(block, x, lambda.segment(problem.constraintOffset(b), block.rows()));
  }
  EXPECT_LT(relativeError(problemJacobian(problem, x), stacked), 1e-12);
  EXPECT_LT(relativeError(problemHessian(problem, x, sigma, lambda), hessian), kTolerance);

  // Residual form: f = ½‖r‖² and ∂r/∂x matches the residuals' differences.
  Eigen::VectorXd r(problem.residualCount());
  ASSERT_TRUE(problem.residuals(x.data(), r.data()).ok());
  EXPECT_NEAR(0.5 * r.squaredNorm(), problem.objective(x.data()), 1e-9 * (1.0 + problem.objective(x.data())));
  Eigen::MatrixXd residual_jacobian = Eigen::MatrixXd::Zero(problem.residualCount(), problem.variableCount());
  const SparsityPattern& p = problem.residualJacobianPattern();
  for (int k = 0; k < p.nonZeros(); ++k)
    residual_jacobian(p.rows[static_cast<std::size_t>(k)], p.cols[static_cast<std::size_t>(k)]) +=
        problem.residualJacobianValues()[static_cast<std::size_t>(k)];
  Eigen::VectorXd gradient(x.size());
  ASSERT_TRUE(problem.objectiveGradient(x.data(), gradient.data()).ok());
  EXPECT_LT(relativeError(residual_jacobian.transpose() * r, gradient), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Derivatives, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace kleg::test
