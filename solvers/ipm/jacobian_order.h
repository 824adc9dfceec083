#pragma once
/// The entries of J's free columns listed row by row and column by column,
/// for the products J v and Jᵀ v that sum each row or column in a register.
/// Within a row the entries keep the pattern's order (by column), within a
/// column the order of their rows: the order in which a scatter over the
/// pattern, which is sorted by (row, column), adds them. Made with the
/// analysis of the fronts (StagedKkt) and kept with it.

#include <vector>

#include "kleg/core/nlp/sparse_writer.h"

namespace kleg {

struct JacobianOrder {
  JacobianOrder() = default;
  /// The order of `pattern` (rows × columns), columns with fixed[j] left out.
  JacobianOrder(const SparsityPattern& pattern, int rows, int columns, const std::vector<char>& fixed);

  /// Row r's entries: row_entry[row_start[r] ...], indices into the pattern.
  std::vector<int> row_start, row_entry;
  /// Column j's entries: column_entry[column_start[j] ...], each entry's row column_row[...].
  std::vector<int> column_start, column_entry, column_row;
};

}  // namespace kleg
