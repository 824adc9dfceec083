#pragma once
/// A stable counting sort of indices by a small integer key: linear in the
/// entries, for patterns and cost rows with thousands of entries.

#include <cstddef>
#include <vector>

namespace kleg {

/// Indices 0..n−1 grouped by key, each group in index order: key b holds
/// order[starts[b]] .. order[starts[b + 1] − 1].
struct KeyGroups {
  std::vector<int> starts;  ///< keys + 1 values
  std::vector<int> order;
};

/// `key(k)` in [0, keys) for each k in [0, n).
template <class Key>
KeyGroups groupByKey(std::size_t n, int keys, Key key) {
  KeyGroups groups;
  groups.starts.assign(static_cast<std::size_t>(keys) + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++groups.starts[static_cast<std::size_t>(key(k)) + 1];
  for (std::size_t b = 1; b < groups.starts.size(); ++b) groups.starts[b] += groups.starts[b - 1];
  std::vector<int> next(groups.starts.begin(), groups.starts.end() - 1);
  groups.order.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    groups.order[static_cast<std::size_t>(next[static_cast<std::size_t>(key(k))]++)] = static_cast<int>(k);
  return groups;
}

}  // namespace kleg
