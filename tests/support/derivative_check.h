#pragma once
/// Dense views of block derivatives and their central finite differences, to
/// check every analytic derivative against the values it differentiates.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/nlp/problem.h"

namespace kleg::test {

/// (row, col) as a block emits them, in order (a Hessian's in the lower triangle).
using Entries = std::vector<std::pair<int, int>>;

/// ∂g/∂x of one block, dense (rows × n).
Eigen::MatrixXd blockJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x);
/// Σ λ_r ∇²g_r of one block, dense and symmetric (n × n).
Eigen::MatrixXd blockHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda);
Entries jacobianEntries(const ConstraintBlock& block, const Eigen::VectorXd& x);
Entries hessianEntries(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda);
Entries entriesOf(const SparsityPattern& pattern);

/// Central differences of the block's values.
Eigen::MatrixXd numericJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x, double step);
/// Central differences of λᵀ J(x) (the analytic Jacobian), giving Σ λ_r ∇²g_r.
Eigen::MatrixXd numericHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                               double step);

/// The assembled matrices of a problem, dense.
Eigen::MatrixXd problemJacobian(const Problem& problem, const Eigen::VectorXd& x);
Eigen::MatrixXd problemHessian(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                               const Eigen::VectorXd& lambda);
/// ∂r/∂x of the objective's residuals, dense.
Eigen::MatrixXd residualJacobian(const Problem& problem);

/// Central differences of the objective, of all constraint rows, of the
/// objective's residuals, and of σ∇f + Jᵀλ (analytic gradient and Jacobian),
/// the Hessian of the Lagrangian.
Eigen::VectorXd numericGradient(const Problem& problem, const Eigen::VectorXd& x, double step);
Eigen::MatrixXd numericJacobian(const Problem& problem, const Eigen::VectorXd& x, double step);
Eigen::MatrixXd numericResidualJacobian(const Problem& problem, const Eigen::VectorXd& x, double step);
Eigen::MatrixXd numericLagrangianHessian(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                                         const Eigen::VectorXd& lambda, double step);

/// The whole Jacobian, the objective gradient and the Hessian of the
/// Lagrangian at x (with σ and the multipliers `lambda`) against central
/// differences, each within `tolerance` by relativeError. The gradient takes
/// a step of 1e-4: every objective is quadratic, so a larger step is exact
/// and rounds less.
void expectDerivativesMatchCentralDifferences(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                                              const Eigen::VectorXd& lambda, double step, double tolerance);

/// max |a − b| / (1 + max |b|).
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
/// The largest |m(r, c)| over the (r, c) that are not entries, nor mirror one when `symmetric`.
double largestOutside(const Eigen::MatrixXd& m, const Entries& entries, bool symmetric);

}  // namespace kleg::test
