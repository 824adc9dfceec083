#pragma once
/// Dense views of block derivatives and their central finite differences, to
/// check every analytic derivative against the values it differentiates.

#include <Eigen/Core>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/nlp/problem.h"

namespace kleg::test {

/// ∂g/∂x of one block, dense (rows × n).
Eigen::MatrixXd blockJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x);
/// Σ λ_r ∇²g_r of one block, dense and symmetric (n × n).
Eigen::MatrixXd blockHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda);

/// Central differences of the block's values.
Eigen::MatrixXd numericJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x, double step);
/// Central differences of λᵀ J(x) (the analytic Jacobian), giving Σ λ_r ∇²g_r.
Eigen::MatrixXd numericHessian(const ConstraintBlock& block, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                               double step);

/// The assembled matrices of a problem, dense.
Eigen::MatrixXd problemJacobian(const Problem& problem, const Eigen::VectorXd& x);
Eigen::MatrixXd problemHessian(const Problem& problem, const Eigen::VectorXd& x, double sigma,
                               const Eigen::VectorXd& lambda);

/// Central differences of the objective and of its analytic gradient.
Eigen::VectorXd numericGradient(const Problem& problem, const Eigen::VectorXd& x, double step);
Eigen::MatrixXd numericObjectiveHessian(const Problem& problem, const Eigen::VectorXd& x, double step);

/// max |a − b| / (1 + max |b|).
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace kleg::test
