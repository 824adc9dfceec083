#include "support/derivative_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace kleg::test {
namespace {

/// Fills a dense matrix through a block's recorded pattern.
template <typename Emit>
Eigen::MatrixXd dense(int rows, int cols, bool lower, Emit emit) {
  std::vector<std::pair<int, int>> pattern;
  SparseWriter recorder = SparseWriter::recorder(&pattern, lower);
  emit(recorder);
  std::vector<int> slots;
  const SparsityPattern unique = compressPattern(pattern, &slots);
  std::vector<double> values(static_cast<std::size_t>(unique.nonZeros()), 0.0);
  SparseWriter filler = SparseWriter::filler(values.data(), slots.data(), lower);
  emit(filler);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (int k = 0; k < unique.nonZeros(); ++k) {
    const int r = unique.rows[static_cast<std::size_t>(k)], c = unique.cols[static_cast<std::size_t>(k)];
    m(r, c) += values[static_cast<std::size_t>(k)];
    if (lower && r != c) m(c, r) += values[static_cast<std::size_t>(k)];
  }
  return m;
}

Eigen::MatrixXd denseFromPattern(const SparsityPattern& p, const std::vector<double>& values, int rows, int cols,
                                 bool symmetric) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (int k = 0; k < p.nonZeros(); ++k) {
    const int r = p.rows[static_cast<std::size_t>(k)], c = p.cols[static_cast<std::size_t>(k)];
    m(r, c) += values[static_cast<std::size_t>(k)];
    if (symmetric && r != c) m(c, r) += values[static_cast<std::size_t>(k)];
  }
  return m;
}

}  // namespace

Eigen::MatrixXd blockJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x) {
  return dense(block.rows(), static_cast<int>(x.size()), false,
               [&](SparseWriter& w) { block.jacobian(x.data(), w); });
}

Eigen::MatrixXd blockHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda) {
  const int n = static_cast<int>(x.size());
  return dense(n, n, true, [&](SparseWriter& w) { block.hessian(x.data(), lambda.data(), w); });
}

Eigen::MatrixXd numericJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x, double step) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd J(block.rows(), n);
  Eigen::VectorXd plus(block.rows()), minus(block.rows()), xp = x;
  for (int j = 0; j < n; ++j) {
    xp[j] = x[j] + step;
    block.values(xp.data(), plus.data());
    xp[j] = x[j] - step;
    block.values(xp.data(), minus.data());
    xp[j] = x[j];
    J.col(j) = (plus - minus) / (2.0 * step);
  }
  return J;
}

Eigen::MatrixXd numericHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                               double step) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd H(n, n);
  Eigen::VectorXd xp = x;
  for (int j = 0; j < n; ++j) {
    xp[j] = x[j] + step;
    const Eigen::VectorXd plus = blockJacobian(block, xp).transpose() * lambda;
    xp[j] = x[j] - step;
    const Eigen::VectorXd minus = blockJacobian(block, xp).transpose() * lambda;
    xp[j] = x[j];
    H.col(j) = (plus - minus) / (2.0 * step);
  }
  return H;
}

Eigen::MatrixXd problemJacobian(const Problem& problem, const Eigen::VectorXd& x) {
  std::vector<double> values(static_cast<std::size_t>(problem.jacobianPattern().nonZeros()));
  const EvaluationStatus status = problem.jacobianValues(x.data(), values.data());
  EXPECT_TRUE(status.ok()) << status.message();
  return denseFromPattern(problem.jacobianPattern(), values, problem.constraintCount(), problem.variableCount(), false);
}

Eigen::MatrixXd problemHessian(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                               const Eigen::VectorXd& lambda) {
  std::vector<double> values(static_cast<std::size_t>(problem.hessianPattern().nonZeros()));
  const EvaluationStatus status = problem.hessianValues(x.data(), sigma, lambda.data(), values.data());
  EXPECT_TRUE(status.ok()) << status.message();
  return denseFromPattern(problem.hessianPattern(), values, problem.variableCount(), problem.variableCount(), true);
}

Eigen::VectorXd numericGradient(const Problem& problem, const Eigen::VectorXd& x, double step) {
  Eigen::VectorXd g(x.size()), xp = x;
  for (int j = 0; j < x.size(); ++j) {
    xp[j] = x[j] + step;
    const double plus = problem.objective(xp.data());
    xp[j] = x[j] - step;
    const double minus = problem.objective(xp.data());
    xp[j] = x[j];
    g[j] = (plus - minus) / (2.0 * step);
  }
  return g;
}

Eigen::MatrixXd numericObjectiveHessian(const Problem& problem, const Eigen::VectorXd& x, double step) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd H(n, n);
  Eigen::VectorXd xp = x, plus(n), minus(n);
  for (int j = 0; j < n; ++j) {
    xp[j] = x[j] + step;
    EXPECT_TRUE(problem.objectiveGradient(xp.data(), plus.data()).ok());
    xp[j] = x[j] - step;
    EXPECT_TRUE(problem.objectiveGradient(xp.data(), minus.data()).ok());
    xp[j] = x[j];
    H.col(j) = (plus - minus) / (2.0 * step);
  }
  return H;
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

}  // namespace kleg::test
