#include "kleg/core/nlp/sparse_writer.h"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "kleg/core/nlp/counting_sort.h"

namespace kleg {

SparseWriter SparseWriter::recorder(std::vector<std::pair<int, int>>* pattern, bool lower_triangle) {
  SparseWriter w;
  w.pattern_ = pattern;
  w.lower_ = lower_triangle;
  return w;
}

SparseWriter SparseWriter::filler(double* values, const int* slots, bool lower_triangle) {
  SparseWriter w;
  w.values_ = values;
  w.slots_ = slots;
  w.lower_ = lower_triangle;
  return w;
}

namespace {

constexpr std::ptrdiff_t kInsertionSortLength = 32;  ///< longer rows are merge-sorted

/// The recorded entries' indices sorted by (row, col), equal entries in the
/// order recorded: a counting sort by row, then each row in column order, by
/// insertion where it has few entries (most have a handful).
std::vector<int> sortedOrder(const std::vector<std::pair<int, int>>& recorded, int rows) {
  KeyGroups groups = groupByKey(recorded.size(), rows, [&](std::size_t k) { return recorded[k].first; });
  const std::vector<int>& starts = groups.starts;
  std::vector<int>& order = groups.order;
  const auto col = [&](int k) { return recorded[static_cast<std::size_t>(k)].second; };
  for (std::size_t r = 0; r + 1 < starts.size(); ++r) {
    int* const first = order.data() + starts[r];
    int* const last = order.data() + starts[r + 1];
    if (last - first > kInsertionSortLength) {
      std::stable_sort(first, last, [&](int a, int b) { return col(a) < col(b); });
      continue;
    }
    for (int* i = first + 1; i < last; ++i) {
      const int k = *i;
      int* j = i;
      for (; j > first && col(*(j - 1)) > col(k); --j) *j = *(j - 1);
      *j = k;
    }
  }
  return std::move(groups.order);
}

}  // namespace

SparsityPattern compressPattern(const std::vector<std::pair<int, int>>& recorded, std::vector<int>* slots) {
  int rows = 0;
  for (const auto& entry : recorded) rows = std::max(rows, entry.first + 1);
  const std::vector<int> order = sortedOrder(recorded, rows);
  // Equal entries are adjacent in `order`: each run is one slot.
  slots->resize(recorded.size());
  int* const slot = slots->data();
  int last = -1;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int e = order[k];
    if (k == 0 || recorded[static_cast<std::size_t>(e)] != recorded[static_cast<std::size_t>(order[k - 1])]) ++last;
    slot[e] = last;
  }
  SparsityPattern pattern;
  pattern.rows.resize(static_cast<std::size_t>(last + 1));
  pattern.cols.resize(static_cast<std::size_t>(last + 1));
  for (std::size_t e = 0; e < recorded.size(); ++e) {
    pattern.rows[static_cast<std::size_t>(slot[e])] = recorded[e].first;
    pattern.cols[static_cast<std::size_t>(slot[e])] = recorded[e].second;
  }
  return pattern;
}

std::vector<int> rowStarts(const SparsityPattern& pattern, int rows) {
  std::vector<int> starts(static_cast<std::size_t>(rows) + 1, 0);
  for (int r : pattern.rows) ++starts[static_cast<std::size_t>(r) + 1];
  for (std::size_t r = 0; r < static_cast<std::size_t>(rows); ++r) starts[r + 1] += starts[r];
  return starts;
}

}  // namespace kleg
