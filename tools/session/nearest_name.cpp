#include "kleg/tools/session/nearest_name.h"

#include <algorithm>
#include <cstddef>

namespace kleg::session {
namespace {

/// Edits (insertions, deletions, substitutions) that turn `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearestName(const std::string& name, const std::vector<std::string>& names) {
  std::string nearest;
  std::size_t best = 3;  // suggest only what is at most two edits away
  for (const std::string& candidate : names)
    if (const std::size_t distance = editDistance(name, candidate); distance < best) best = distance, nearest = candidate;
  return nearest;
}

}  // namespace kleg::session
