#include "kleg/solvers/ipm/jacobian_order.h"

namespace kleg {

JacobianOrder::JacobianOrder(const SparsityPattern& pattern, int rows, int columns, const std::vector<char>& fixed) {
  // Two stable counting sorts of the free columns' entries, by row and by column.
  row_start.assign(static_cast<std::size_t>(rows) + 1, 0);
  column_start.assign(static_cast<std::size_t>(columns) + 1, 0);
  int free_entries = 0;
  for (int k = 0; k < pattern.nonZeros(); ++k) {
    if (fixed[pattern.cols[k]]) continue;
    ++row_start[pattern.rows[k] + 1];
    ++column_start[pattern.cols[k] + 1];
    ++free_entries;
  }
  for (std::size_t r = 1; r < row_start.size(); ++r) row_start[r] += row_start[r - 1];
  for (std::size_t c = 1; c < column_start.size(); ++c) column_start[c] += column_start[c - 1];
  row_entry.resize(static_cast<std::size_t>(free_entries));
  column_entry.resize(static_cast<std::size_t>(free_entries));
  column_row.resize(static_cast<std::size_t>(free_entries));
  std::vector<int> row_next(row_start.begin(), row_start.end() - 1);
  std::vector<int> column_next(column_start.begin(), column_start.end() - 1);
  for (int k = 0; k < pattern.nonZeros(); ++k) {
    const int c = pattern.cols[k];
    if (fixed[c]) continue;
    row_entry[row_next[pattern.rows[k]]++] = k;
    const int e = column_next[c]++;
    column_entry[e] = k;
    column_row[e] = pattern.rows[k];
  }
}

}  // namespace kleg
