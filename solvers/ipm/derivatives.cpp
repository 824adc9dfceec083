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

EvaluationStatus Derivatives::evaluateJacobian(const Problem& problem, const double* x) {
  EvaluationStatus status = problem.jacobianValues(
      x, jacobian.data(), linear_rows_known_ ? Problem::JacobianPart::kVarying : Problem::JacobianPart::kAll);
  if (!status) return status;
  linear_rows_known_ = true;
  jacobianWritten();
  return status;
}

void Derivatives::jacobianWritten() {
  const std::vector<int>& entries = order_->column_entry;
  for (std::size_t e = 0; e < entries.size(); ++e) by_column_[e] = jacobian[entries[e]];
}

void Derivatives::multiplyJacobianTransposed(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  // Each column's terms in the order of their rows, as a scatter over the pattern adds them.
  const JacobianOrder& o = *order_;
  for (Eigen::Index j = 0; j < out.size(); ++j) {
    double sum = 0.0;  // a fixed column has no entries
    for (int e = o.column_start[j]; e < o.column_start[j + 1]; ++e) sum += by_column_[e] * v[o.column_row[e]];
    out[j] = sum;
  }
}

void Derivatives::multiplyJacobian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const JacobianOrder& o = *order_;
  const std::vector<int>& cols = jacobian_pattern_.cols;
  for (Eigen::Index r = 0; r < out.size(); ++r) {
    double sum = 0.0;
    for (int e = o.row_start[r]; e < o.row_start[r + 1]; ++e) {
      const int k = o.row_entry[e];
      sum += jacobian[k] * v[cols[k]];
    }
    out[r] = sum;
  }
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
