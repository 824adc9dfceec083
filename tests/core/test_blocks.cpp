/// Every block variant of the factory (support/block_factory.h), at random
/// points: its values, its Jacobian against central differences of the values,
/// its Hessian of λᵀg against central differences of the Jacobian, and that
/// what it emits stays in the pattern recorded when the problem was assembled.
/// A cost block is checked the same way through its objective, gradient,
/// Hessian and residuals. Last, the friction block's row count.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "kleg/core/blocks/friction_pyramid_constraint.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/gap_terrain.h"
#include "kleg/core/terrain/slope_terrain.h"
#include "support/block_factory.h"
#include "support/derivative_check.h"

namespace kleg::test {
namespace {

constexpr int kTrials = 4;
constexpr double kTolerance = 1e-6;

Eigen::VectorXd randomMultipliers(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = unit(rng);
  return v;
}

class BlockDerivatives : public ::testing::TestWithParam<BlockVariant> {};

TEST_P(BlockDerivatives, ValuesFillEveryRowAndRepeat) {
  const BlockUnderTest b = GetParam().make();
  std::mt19937 rng(3);
  if (const ConstraintBlock* block = b.constraint()) {
    ASSERT_GT(block->rows(), 0);
    for (int r = 0; r < block->rows(); ++r) {
      EXPECT_LE(block->lower()[r], block->upper()[r]) << "row " << r;
      EXPECT_TRUE(std::isfinite(block->lower()[r]) || std::isfinite(block->upper()[r])) << "row " << r << " is free";
    }
    for (int trial = 0; trial < kTrials; ++trial) {
      const Eigen::VectorXd x = b.randomPoint(rng);
      // One row more than the block has, to catch a write past its end.
      const double unset = std::nan("");
      Eigen::VectorXd g = Eigen::VectorXd::Constant(block->rows() + 1, unset);
      Eigen::VectorXd again = g;
      block->values(x.data(), g.data());
      block->values(x.data(), again.data());
      EXPECT_TRUE(g.head(block->rows()).allFinite());
      EXPECT_TRUE(std::isnan(g[block->rows()])) << "a value written past the block's rows";
      EXPECT_EQ(g.head(block->rows()), again.head(block->rows()));
    }
  }
  if (const QuadraticCost* cost = b.cost()) {
    ASSERT_GT(cost->residualCount(), 0);
    for (const QuadraticCost::Coefficient& c : cost->coefficients) {
      EXPECT_LT(c.row, cost->residualCount());
      EXPECT_LT(c.col, b.problem.variableCount());
    }
    for (int trial = 0; trial < kTrials; ++trial) {
      const Eigen::VectorXd x = b.randomPoint(rng);
      const double f = b.problem.objective(x.data());
      Eigen::VectorXd r(b.problem.residualCount());
      ASSERT_TRUE(b.problem.residuals(x.data(), r.data()).ok());
      EXPECT_GT(f, 0.0);
      EXPECT_NEAR(0.5 * r.squaredNorm(), f, 1e-12 * f);
      EXPECT_NEAR(b.problem.objectiveTerms(x.data()).at(costTermName(cost->term)), f, 1e-12 * f);
    }
  }
}

TEST_P(BlockDerivatives, JacobianMatchesCentralDifferencesOfTheValues) {
  const BlockUnderTest b = GetParam().make();
  std::mt19937 rng(5);
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::VectorXd x = b.randomPoint(rng);
    if (const ConstraintBlock* block = b.constraint()) {
      const Eigen::MatrixXd J = blockJacobian(*block, x);
      EXPECT_GT(J.cwiseAbs().maxCoeff(), 0.0);
      EXPECT_LT(relativeError(J, numericJacobian(*block, x, b.step)), kTolerance);
    }
    if (b.cost() != nullptr) {
      Eigen::VectorXd gradient(x.size()), r(b.problem.residualCount());
      ASSERT_TRUE(b.problem.objectiveGradient(x.data(), gradient.data()).ok());
      EXPECT_GT(gradient.cwiseAbs().maxCoeff(), 0.0);
      EXPECT_LT(relativeError(gradient, numericGradient(b.problem, x, b.step)), kTolerance);
      ASSERT_TRUE(b.problem.residuals(x.data(), r.data()).ok());
      const Eigen::MatrixXd Jr = residualJacobian(b.problem);
      EXPECT_LT(relativeError(Jr, numericResidualJacobian(b.problem, x, b.step)), kTolerance);
      EXPECT_LT(relativeError(Jr.transpose() * r, gradient), 1e-12);
    }
  }
}

TEST_P(BlockDerivatives, HessianMatchesCentralDifferencesOfTheJacobian) {
  const BlockUnderTest b = GetParam().make();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> factor(0.5, 2.0);
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::VectorXd x = b.randomPoint(rng);
    const double sigma = factor(rng);
    const Eigen::VectorXd lambda = randomMultipliers(b.problem.constraintCount(), rng);
    if (const ConstraintBlock* block = b.constraint()) {
      const Eigen::MatrixXd H = blockHessian(*block, x, lambda);
      EXPECT_LT(relativeError(H, numericHessian(*block, x, lambda, b.step)), kTolerance);
    }
    if (b.cost() != nullptr) {
      // σ∇²f, with σ the factor a solver puts on the objective.
      const Eigen::MatrixXd H = problemHessian(b.problem, x, sigma, lambda);
      EXPECT_GT(H.cwiseAbs().maxCoeff(), 0.0);
      EXPECT_LT(relativeError(H, numericLagrangianHessian(b.problem, x, sigma, lambda, b.step)), kTolerance);
    }
  }
}

TEST_P(BlockDerivatives, EntriesStayInTheDeclaredPattern) {
  const BlockUnderTest b = GetParam().make();
  const Eigen::VectorXd x0 = b.problem.initialGuess();
  const int n = b.problem.variableCount();
  std::mt19937 rng(11);
  for (int trial = 0; trial < kTrials; ++trial) {
    const Eigen::VectorXd x = b.randomPoint(rng);
    const Eigen::VectorXd lambda = randomMultipliers(b.problem.constraintCount(), rng);
    const double sigma = b.cost() != nullptr ? 1.0 : 0.0;
    if (const ConstraintBlock* block = b.constraint()) {
      // The assembler records the entries once, at x0 with unit multipliers,
      // and later fills values into those slots in the order emitted: a block
      // that emitted other entries would fill the wrong slots, or past them.
      const Entries jacobian = jacobianEntries(*block, x);
      const Entries hessian = hessianEntries(*block, x, lambda);
      ASSERT_EQ(jacobian, jacobianEntries(*block, x0));
      ASSERT_EQ(hessian, hessianEntries(*block, x0, Eigen::VectorXd::Ones(block->rows())));
      for (const auto& [row, col] : jacobian) {
        EXPECT_TRUE(row >= 0 && row < block->rows() && col >= 0 && col < n) << row << ", " << col;
      }
      for (const auto& [row, col] : hessian) EXPECT_TRUE(col >= 0 && col <= row && row < n) << row << ", " << col;
      EXPECT_LT(relativeError(problemJacobian(b.problem, x), blockJacobian(*block, x)), 1e-15);
      EXPECT_LT(relativeError(problemHessian(b.problem, x, 0.0, lambda), blockHessian(*block, x, lambda)), 1e-15);
      const Eigen::MatrixXd fd = numericJacobian(*block, x, b.step);
      EXPECT_LT(largestOutside(fd, jacobian, false), kTolerance * (1.0 + fd.cwiseAbs().maxCoeff()));
    }
    // Nothing the differences see lies outside the assembled Hessian's pattern.
    const Eigen::MatrixXd fd = numericLagrangianHessian(b.problem, x, sigma, lambda, b.step);
    EXPECT_LT(largestOutside(fd, entriesOf(b.problem.hessianPattern()), true),
              kTolerance * (1.0 + fd.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(Factory, BlockDerivatives, ::testing::ValuesIn(blockVariants()),
                         [](const ::testing::TestParamInfo<BlockVariant>& info) { return info.param.name; });

BlockUnderTest makeVariant(const std::string& name) {
  for (const BlockVariant& variant : blockVariants())
    if (variant.name == name) return variant.make();
  throw std::logic_error("no block variant " + name);
}

TEST(FrictionPyramid, TheForceLimitIsAFifthRowUnlessTheNormalIsEzEverywhere) {
  EXPECT_TRUE(FrictionPyramidConstraint::normalLimitIsBound(FlatTerrain(0.1)));
  EXPECT_TRUE(FrictionPyramidConstraint::normalLimitIsBound(GapTerrain(0.3, 0.2)));
  EXPECT_FALSE(FrictionPyramidConstraint::normalLimitIsBound(SlopeTerrain(-1.0, 0.3)));
  // The factory's friction blocks hold two legs on two intervals.
  EXPECT_EQ(makeVariant("friction_flat_max_force").constraint()->rows(), 2 * 2 * 4);
  EXPECT_EQ(makeVariant("friction_slope_max_force").constraint()->rows(), 2 * 2 * 5);
}

}  // namespace
}  // namespace kleg::test
