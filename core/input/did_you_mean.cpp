#include "kleg/core/input/did_you_mean.h"

#include <algorithm>

namespace kleg {

int editDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: Levenshtein plus the swap of two neighbours,
  // the commonest slip of a typing hand (heigth).
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string nearestName(const std::string& name, const std::vector<std::string>& known) {
  constexpr int kMostEdits = 2;
  std::string nearest;
  int best = kMostEdits + 1;
  // A name no longer than the edits could be anything: no guess.
  if (name.size() <= static_cast<std::size_t>(kMostEdits)) return nearest;
  for (const std::string& candidate : known)
    if (const int d = editDistance(name, candidate); d < best) best = d, nearest = candidate;
  return nearest;
}

}  // namespace kleg
