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

SparsityPattern compressPattern(const std::vector<std::pair<int, int>>& recorded, std::vector<int>* slots) {
  std::vector<int> order(recorded.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return recorded[a] < recorded[b]; });
  SparsityPattern pattern;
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
