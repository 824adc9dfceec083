#include "kleg/solvers/ipm/derivatives.h"

namespace kleg {

Derivatives::Derivatives(const Problem& problem, const std::vector<char>& fixed)
    : gradient(problem.variableCount()),
      jty(problem.variableCount()),
      jacobian(static_cast<std::size_t>(problem.jacobianPattern().nonZeros())),
      hessian(static_cast<std::size_t>(problem.hessianPattern().nonZeros())),
      jacobian_pattern_(problem.jacobianPattern()),
      hessian_pattern_(problem.hessianPattern()),
      fixed_(fixed) {}

void Derivatives::multiplyJacobianTransposed(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const SparsityPattern& p = jacobian_pattern_;
  out.setZero();
  for (int k = 0; k < p.nonZeros(); ++k) out[p.cols[k]] += jacobian[k] * v[p.rows[k]];
  for (Eigen::Index j = 0; j < out.size(); ++j)
    if (fixed_[j]) out[j] = 0.0;
}

void Derivatives::multiplyJacobian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const SparsityPattern& p = jacobian_pattern_;
  out.setZero();
  for (int k = 0; k < p.nonZeros(); ++k)
    if (!fixed_[p.cols[k]]) out[p.rows[k]] += jacobian[k] * v[p.cols[k]];
}

void Derivatives::multiplyHessian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const SparsityPattern& p = hessian_pattern_;
  out.setZero();
  for (int k = 0; k < p.nonZeros(); ++k) {
    const int a = p.rows[k], b = p.cols[k];
    if (fixed_[a] || fixed_[b]) continue;
    out[a] += hessian[k] * v[b];
    if (a != b) out[b] += hessian[k] * v[a];
  }
}

}  // namespace kleg
