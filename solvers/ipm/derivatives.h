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
  void useOrder(const JacobianOrder& order) { order_ = &order; }

  Eigen::VectorXd gradient;      ///< ∇f
  Eigen::VectorXd jty;           ///< Jᵀy at the iterate, kept by the method
  std::vector<double> jacobian;  ///< J's values, in the Problem's pattern
  std::vector<double> hessian;   ///< the Lagrangian's Hessian, lower triangle, in the Problem's pattern

  void multiplyJacobianTransposed(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  void multiplyJacobian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  void multiplyHessian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;

 private:
  const SparsityPattern &jacobian_pattern_, &hessian_pattern_;
  const std::vector<char>& fixed_;
  const JacobianOrder* order_ = nullptr;
};

}  // namespace kleg
