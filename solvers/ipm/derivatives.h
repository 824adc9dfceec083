#pragma once
/// The derivatives of the Problem at kleg-ipm's iterate, in the Problem's
/// sparsity patterns, and the products with them that the method and its
/// Newton system take. Fixed variables are left out of every product.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/nlp/problem.h"

namespace kleg {

struct Derivatives {
  Derivatives(const Problem& problem, const std::vector<char>& fixed);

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
  // J's entries of free columns, row by row (the pattern's order) and
  // column by column (by row within a column): each product sums an
  // entry's terms in a register, in the order the scatter over the
  // pattern would add them.
  std::vector<int> row_start_, row_entry_, column_start_, column_entry_;
};

}  // namespace kleg
