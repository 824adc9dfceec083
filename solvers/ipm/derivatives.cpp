#include "kleg/solvers/ipm/derivatives.h"

namespace kleg {

Derivatives::Derivatives(const Problem& problem, const std::vector<char>& fixed)
    : gradient(problem.variableCount()),
      jty(problem.variableCount()),
      jacobian(static_cast<std::size_t>(problem.jacobianPattern().nonZeros())),
      hessian(static_cast<std::size_t>(problem.hessianPattern().nonZeros())),
      jacobian_pattern_(problem.jacobianPattern()),
      hessian_pattern_(problem.hessianPattern()),
      fixed_(fixed) {
  // Two stable counting sorts of the free columns' entries, by row and by column.
  const SparsityPattern& p = jacobian_pattern_;
  row_start_.assign(static_cast<std::size_t>(problem.constraintCount()) + 1, 0);
  column_start_.assign(static_cast<std::size_t>(problem.variableCount()) + 1, 0);
  int free_entries = 0;
  for (int k = 0; k < p.nonZeros(); ++k) {
    if (fixed_[p.cols[k]]) continue;
    ++row_start_[p.rows[k] + 1];
    ++column_start_[p.cols[k] + 1];
    ++free_entries;
  }
  for (std::size_t r = 1; r < row_start_.size(); ++r) row_start_[r] += row_start_[r - 1];
  for (std::size_t c = 1; c < column_start_.size(); ++c) column_start_[c] += column_start_[c - 1];
  row_entry_.resize(static_cast<std::size_t>(free_entries));
  column_entry_.resize(static_cast<std::size_t>(free_entries));
  std::vector<int> row_next(row_start_.begin(), row_start_.end() - 1);
  std::vector<int> column_next(column_start_.begin(), column_start_.end() - 1);
  for (int k = 0; k < p.nonZeros(); ++k) {
    if (fixed_[p.cols[k]]) continue;
    row_entry_[row_next[p.rows[k]]++] = k;
    column_entry_[column_next[p.cols[k]]++] = k;
  }
}

void Derivatives::multiplyJacobianTransposed(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const std::vector<int>& rows = jacobian_pattern_.rows;
  for (Eigen::Index j = 0; j < out.size(); ++j) {
    double sum = 0.0;  // a fixed column has no entries
    for (int e = column_start_[j]; e < column_start_[j + 1]; ++e) {
      const int k = column_entry_[e];
      sum += jacobian[k] * v[rows[k]];
    }
    out[j] = sum;
  }
}

void Derivatives::multiplyJacobian(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  const std::vector<int>& cols = jacobian_pattern_.cols;
  for (Eigen::Index r = 0; r < out.size(); ++r) {
    double sum = 0.0;
    for (int e = row_start_[r]; e < row_start_[r + 1]; ++e) {
      const int k = row_entry_[e];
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
