#include "kleg/solvers/ipm/diagonal_columns.h"

#include <cmath>

namespace kleg {

std::vector<DiagonalColumn> diagonalColumns(const Problem& problem, const std::vector<char>& fixed) {
  const int n = problem.variableCount();
  const SparsityPattern& jacobian = problem.jacobianPattern();
  // Per column: its Jacobian entries (counted up to two) and the last of them.
  std::vector<int> entries(static_cast<std::size_t>(n), 0), last(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < jacobian.nonZeros(); ++k) {
    const int j = jacobian.cols[k];
    if (entries[j] < 2) ++entries[j];
    last[j] = k;
  }
  // A Hessian entry, on the diagonal or off it, couples the column.
  const SparsityPattern& hessian = problem.hessianPattern();
  for (int k = 0; k < hessian.nonZeros(); ++k) entries[hessian.rows[k]] = entries[hessian.cols[k]] = 2;
  const Eigen::VectorXd &xl = problem.variableLower(), &xu = problem.variableUpper();
  std::vector<DiagonalColumn> columns;
  for (int j = 0; j < n; ++j)
    if (!fixed[j] && entries[j] == 1 && (std::isfinite(xl[j]) || std::isfinite(xu[j])))
      columns.push_back({j, jacobian.rows[last[j]], last[j]});
  return columns;
}

std::vector<char> leftOutOfFronts(const std::vector<char>& fixed, const std::vector<DiagonalColumn>& columns) {
  std::vector<char> left_out = fixed;
  for (const DiagonalColumn& c : columns) left_out[c.column] = 1;
  return left_out;
}

}  // namespace kleg
