#pragma once
/// Writes the nonzeros of a sparse matrix in the order a block produces them.
/// A block has one function that emits its derivative entries; the assembler
/// calls it once to record the pattern and then, at every evaluation, to fill
/// the values into that fixed pattern. Duplicates are allowed and summed, so a
/// block never has to merge its own entries. The fill checks that a block
/// emits exactly as many entries as it declared.

#include <Eigen/Core>
#include <limits>
#include <utility>
#include <vector>

namespace kleg {

class SparseWriter {
 public:
  /// Recording: `pattern` receives (row, col) pairs. For a symmetric matrix
  /// (a Hessian) only the lower triangle is kept: (i, j) becomes (max, min).
  static SparseWriter recorder(std::vector<std::pair<int, int>>* pattern, bool lower_triangle);
  /// Filling: the k-th emitted value is added to values[slots[k]].
  static SparseWriter filler(double* values, const int* slots, bool lower_triangle);

  /// Rows passed to add() are relative to this offset (the block's first row).
  void setRowOffset(int offset) { row_offset_ = offset; }
  /// Filling writes no more than `count` entries in all; later ones are only
  /// counted, so a block that emits more than its pattern holds is caught by
  /// the count instead of writing past the slots.
  void limitEntries(int count) { limit_ = count; }

  void add(int row, int col, double value) {
    row += row_offset_;
    if (pattern_ != nullptr) {
      if (lower_ && col > row) std::swap(row, col);
      pattern_->emplace_back(row, col);
    } else if (cursor_ < limit_) {
      values_[slots_[cursor_]] += value;
    }
    ++cursor_;
  }

  /// A dense block at (row, col).
  template <typename Derived>
  void addBlock(int row, int col, const Eigen::MatrixBase<Derived>& m) {
    for (int r = 0; r < m.rows(); ++r)
      for (int c = 0; c < m.cols(); ++c) add(row + r, col + c, m(r, c));
  }
  /// s·I (n×n) at (row, col).
  void addDiagonal(int row, int col, double s, int n = 3) {
    for (int k = 0; k < n; ++k) add(row + k, col + k, s);
  }
  /// s·[v]× at (row, col): the six off-diagonal entries of a cross-product
  /// matrix (its diagonal is structurally zero, so it is not emitted).
  void addCrossBlock(int row, int col, const Eigen::Vector3d& v, double s = 1.0) {
    add(row, col + 1, -s * v.z());
    add(row, col + 2, s * v.y());
    add(row + 1, col, s * v.z());
    add(row + 1, col + 2, -s * v.x());
    add(row + 2, col, -s * v.y());
    add(row + 2, col + 1, s * v.x());
  }
  /// The lower triangle of a symmetric block on the diagonal at (index, index).
  template <typename Derived>
  void addSymmetricBlock(int index, const Eigen::MatrixBase<Derived>& m) {
    for (int r = 0; r < m.rows(); ++r)
      for (int c = 0; c <= r; ++c) add(index + r, index + c, m(r, c));
  }

  /// How many entries were emitted.
  int count() const { return cursor_; }

 private:
  SparseWriter() = default;
  std::vector<std::pair<int, int>>* pattern_ = nullptr;
  double* values_ = nullptr;
  const int* slots_ = nullptr;
  bool lower_ = false;
  int row_offset_ = 0;
  int cursor_ = 0;
  int limit_ = std::numeric_limits<int>::max();
};

/// A fixed sparsity pattern in coordinate form, unique entries sorted by (row, col).
struct SparsityPattern {
  std::vector<int> rows;
  std::vector<int> cols;
  int nonZeros() const { return static_cast<int>(rows.size()); }
};

/// Merges recorded entries into a unique pattern and the slot of each entry.
SparsityPattern compressPattern(const std::vector<std::pair<int, int>>& recorded, std::vector<int>* slots);

/// Where each row's entries begin in `pattern` (sorted by row): row r holds
/// entries [starts[r], starts[r + 1]); `rows` + 1 values.
std::vector<int> rowStarts(const SparsityPattern& pattern, int rows);

}  // namespace kleg
