#pragma once
/// What the benchmark programs share: the median of a sample, a
/// comma-separated option split into its items, and the answer to an
/// option a program does not know.

#include <algorithm>
#include <cstdio>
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

/// For an argument that starts with '-' and is none of the program's own
/// options: its usage line, on stdout and status 0 for --help or -h, on
/// stderr and status 2 otherwise. −1 for any other argument (a scenario).
inline int answerOption(const std::string& arg, const char* usage) {
  if (arg == "--help" || arg == "-h") {
    std::printf("usage: %s\n", usage);
    return 0;
  }
  if (!arg.empty() && arg[0] == '-') {
    std::fprintf(stderr, "%s: unknown option\nusage: %s\n", arg.c_str(), usage);
    return 2;
  }
  return -1;
}

}  // namespace kleg::bench
