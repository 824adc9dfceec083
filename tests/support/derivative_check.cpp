#include "support/derivative_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace kleg::test {
namespace {

/// The entries `emit` writes, in order.
template <typename Emit>
Entries recorded(bool lower, Emit emit) {
  Entries entries;
  SparseWriter recorder = SparseWriter::recorder(&entries, lower);
  emit(recorder);
  return entries;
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

/// Fills a dense matrix through a block's recorded pattern.
template <typename Emit>
Eigen::MatrixXd dense(int rows, int cols, bool lower, Emit emit) {
  std::vector<int> slots;
  const SparsityPattern unique = compressPattern(recorded(lower, emit), &slots);
  std::vector<double> values(static_cast<std::size_t>(unique.nonZeros()), 0.0);
  SparseWriter filler = SparseWriter::filler(values.data(), slots.data(), lower);
  emit(filler);
  return denseFromPattern(unique, values, rows, cols, lower);
}

/// Column j is (f(x + h e_j) − f(x − h e_j)) / 2h.
Eigen::MatrixXd centralDifferences(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                   const Eigen::VectorXd& x, double step) {
  Eigen::VectorXd xp = x;
  Eigen::MatrixXd d;
  for (int j = 0; j < x.size(); ++j) {
    xp[j] = x[j] + step;
    const Eigen::VectorXd plus = f(xp);
    xp[j] = x[j] - step;
    const Eigen::VectorXd minus = f(xp);
    xp[j] = x[j];
    if (j == 0) d.resize(plus.size(), x.size());
    d.col(j) = (plus - minus) / (2.0 * step);
  }
  return d;
}

/// x ↦ the `rows` values that `evaluate(x, out)` writes.
template <typename Evaluate>
std::function<Eigen::VectorXd(const Eigen::VectorXd&)> valuesOf(int rows, Evaluate evaluate) {
  return [rows, evaluate](const Eigen::VectorXd& at) {
    Eigen::VectorXd out(rows);
    evaluate(at.data(), out.data());
    return out;
  };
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

Entries jacobianEntries(const ConstraintBlock& block, const Eigen::VectorXd& x) {
  return recorded(false, [&](SparseWriter& w) { block.jacobian(x.data(), w); });
}

Entries hessianEntries(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda) {
  return recorded(true, [&](SparseWriter& w) { block.hessian(x.data(), lambda.data(), w); });
}

Entries entriesOf(const SparsityPattern& pattern) {
  Entries entries;
  for (int k = 0; k < pattern.nonZeros(); ++k)
    entries.emplace_back(pattern.rows[static_cast<std::size_t>(k)], pattern.cols[static_cast<std::size_t>(k)]);
  return entries;
}

Eigen::MatrixXd numericJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x, double step) {
  return centralDifferences(valuesOf(block.rows(), [&](const double* at, double* g) { block.values(at, g); }), x,
                            step);
}

Eigen::MatrixXd numericHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                               double step) {
  return centralDifferences(
      [&](const Eigen::VectorXd& at) -> Eigen::VectorXd { return blockJacobian(block, at).transpose() * lambda; }, x,
      step);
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

Eigen::MatrixXd residualJacobian(const Problem& problem) {
  return denseFromPattern(problem.residualJacobianPattern(), problem.residualJacobianValues(), problem.residualCount(),
                          problem.variableCount(), false);
}

Eigen::VectorXd numericGradient(const Problem& problem, const Eigen::VectorXd& x, double step) {
  return centralDifferences(
             [&](const Eigen::VectorXd& at) { return Eigen::VectorXd::Constant(1, problem.objective(at.data())); },
             x, step)
      .transpose();
}

Eigen::MatrixXd numericJacobian(const Problem& problem, const Eigen::VectorXd& x, double step) {
  return centralDifferences(
      valuesOf(problem.constraintCount(), [&](const double* at, double* g) { EXPECT_TRUE(problem.constraints(at, g).ok()); }), x, step);
}

Eigen::MatrixXd numericResidualJacobian(const Problem& problem, const Eigen::VectorXd& x, double step) {
  return centralDifferences(
      valuesOf(problem.residualCount(), [&](const double* at, double* r) { EXPECT_TRUE(problem.residuals(at, r).ok()); }), x, step);
}

Eigen::MatrixXd numericLagrangianHessian(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                                         const Eigen::VectorXd& lambda, double step) {
  return centralDifferences(
      [&](const Eigen::VectorXd& at) -> Eigen::VectorXd {
        Eigen::VectorXd gradient(at.size());
        EXPECT_TRUE(problem.objectiveGradient(at.data(), gradient.data()).ok());
        return sigma * gradient + problemJacobian(problem, at).transpose() * lambda;
      },
      x, step);
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

double largestOutside(const Eigen::MatrixXd& m, const Entries& entries, bool symmetric) {
  const std::set<std::pair<int, int>> inside(entries.begin(), entries.end());
  double largest = 0.0;
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c)
      if (!inside.count({r, c}) && !(symmetric && inside.count({c, r}))) largest = std::max(largest, std::abs(m(r, c)));
  return largest;
}

void expectDerivativesMatchCentralDifferences(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                                              const Eigen::VectorXd& lambda, double step, double tolerance) {
  EXPECT_LT(relativeError(problemJacobian(problem, x), numericJacobian(problem, x, step)), tolerance) << "Jacobian";
  Eigen::VectorXd gradient(x.size());
  ASSERT_TRUE(problem.objectiveGradient(x.data(), gradient.data()).ok());
  EXPECT_LT(relativeError(gradient, numericGradient(problem, x, 1e-4)), tolerance) << "objective gradient";
  EXPECT_LT(relativeError(problemHessian(problem, x, sigma, lambda),
                          numericLagrangianHessian(problem, x, sigma, lambda, step)),
            tolerance)
      << "Hessian of the Lagrangian";
}

}  // namespace kleg::test
