#pragma once
/// What the benchmark programs share: the median of a sample, and a
/// comma-separated option split into its items.

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace kleg::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> parts;
  std::stringstream stream(list);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  return parts;
}

}  // namespace kleg::bench
