#include "kleg/core/nlp/sparse_writer.h"

#include <algorithm>
#include <numeric>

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

/// `order` stably sorted by key(entry) in [0, keys): a counting sort.
template <class Key>
std::vector<int> stableSortedBy(const std::vector<int>& order, int keys, Key key) {
  std::vector<int> starts(static_cast<std::size_t>(keys) + 1, 0), sorted(order.size());
  for (int k : order) ++starts[static_cast<std::size_t>(key(k)) + 1];
  for (std::size_t b = 1; b < starts.size(); ++b) starts[b] += starts[b - 1];
  for (int k : order) sorted[static_cast<std::size_t>(starts[static_cast<std::size_t>(key(k))]++)] = k;
  return sorted;
}

}  // namespace

SparsityPattern compressPattern(const std::vector<std::pair<int, int>>& recorded, std::vector<int>* slots) {
  // By (row, col), equal entries in the order recorded: two stable counting
  // sorts, by column then by row, in time linear in the entries.
  int rows = 0, cols = 0;
  for (const auto& [r, c] : recorded) rows = std::max(rows, r + 1), cols = std::max(cols, c + 1);
  std::vector<int> order(recorded.size());
  std::iota(order.begin(), order.end(), 0);
  order = stableSortedBy(order, cols, [&](int k) { return recorded[static_cast<std::size_t>(k)].second; });
  order = stableSortedBy(order, rows, [&](int k) { return recorded[static_cast<std::size_t>(k)].first; });
  SparsityPattern pattern;
  pattern.rows.reserve(recorded.size());
  pattern.cols.reserve(recorded.size());
  slots->assign(recorded.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto& entry = recorded[static_cast<std::size_t>(order[k])];
    if (k == 0 || entry != recorded[static_cast<std::size_t>(order[k - 1])]) {
      pattern.rows.push_back(entry.first);
      pattern.cols.push_back(entry.second);
    }
    (*slots)[static_cast<std::size_t>(order[k])] = pattern.nonZeros() - 1;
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
