#pragma once
/// The derivatives of the Problem at kleg-ipm's iterate, in the Problem's
/// sparsity patterns, and the products with them that the method and its
/// Newton system take. Fixed variables are left out of every product.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/solvers/ipm/jacobian_order.h"

namespace kleg {

struct Derivatives {
  Derivatives(const Problem& problem, const std::vector<char>& fixed);
  /// The order of J's entries the products with J and Jᵀ go by, kept with
  /// the analysis of the fronts; given before any product.
  void useOrder(const JacobianOrder& order) {
    order_ = &order;
    by_column_.resize(order.column_entry.size());
  }

  Eigen::VectorXd gradient;      ///< ∇f
  Eigen::VectorXd jty;           ///< Jᵀy at the iterate, kept by the method
  std::vector<double> jacobian;  ///< J's values, in the Problem's pattern
  std::vector<double> hessian;   ///< the Lagrangian's Hessian, lower triangle, in the Problem's pattern

  /// J's values at x into `jacobian`, then jacobianWritten(). After the
  /// first evaluation only the rows of the blocks that are not linear.
  EvaluationStatus evaluateJacobian(const Problem& problem, const double* x);
  /// Copies J's values in column order for the products with Jᵀ, which then
  /// read them as one stream: after every change of `jacobian`.
  void jacobianWritten();

  void multiplyJacobianTransposed(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  void multiplyJacobian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  void multiplyHessian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;

 private:
  const SparsityPattern &jacobian_pattern_, &hessian_pattern_;
  const std::vector<char>& fixed_;
  const JacobianOrder* order_ = nullptr;
  std::vector<double> by_column_;  // J's free entries in the order of order_->column_entry
  bool linear_rows_known_ = false;  // the linear blocks' values are in `jacobian`
};

}  // namespace kleg
