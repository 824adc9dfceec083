#pragma once
/// What the docs tests read: a file of the repository, the lines of its
/// Markdown outside fenced code blocks, a section under its heading, a table
/// row's cells, and a constant of a source file.

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "support/run_kleg.h"

namespace kleg::test {

inline const std::filesystem::path kRoot = std::filesystem::path(KLEG_SOURCE_DIR).lexically_normal();

inline std::string readDoc(const std::string& relative) { return readText(kRoot / relative); }

/// A `constexpr <type> NAME = VALUE;` of a source file, as a number; VALUE
/// may be a literal or a shift `A << B`.
inline double sourceConstant(const std::string& relative, const std::string& name) {
  const std::string text = readText(kRoot / relative);
  std::smatch m;
  if (std::regex_search(text, m, std::regex(name + R"re(\s*=\s*([-+0-9.eE]+)\s*;)re"))) return std::stod(m[1]);
  if (std::regex_search(text, m, std::regex(name + R"re(\s*=\s*(\d+)[uUlL]*\s*<<\s*(\d+)\s*;)re")))
    return std::ldexp(std::stod(m[1]), std::stoi(m[2]));
  return std::nan("");
}

/// The lines of a Markdown text outside fenced code blocks (``` or ~~~).
inline std::vector<std::string> proseLines(const std::string& markdown) {
  std::vector<std::string> prose;
  bool fence = false;
  for (const std::string& line : lines(markdown)) {
    const std::size_t start = line.find_first_not_of(' ');
    const bool marker = start != std::string::npos && (line.compare(start, 3, "```") == 0 || line.compare(start, 3, "~~~") == 0);
    if (marker) {
      fence = !fence;
      continue;
    }
    if (!fence) prose.push_back(line);
  }
  return prose;
}

/// The lines of the section under the heading `title` (e.g. "## robot"),
/// up to the next heading of the same or a higher level.
inline std::vector<std::string> section(const std::string& markdown, const std::string& title) {
  const std::size_t level = title.find(' ');
  std::vector<std::string> body;
  bool inside = false;
  for (const std::string& line : proseLines(markdown)) {
    const std::size_t hashes = line.find_first_not_of('#');
    const bool heading = hashes > 0 && hashes != std::string::npos && line[hashes] == ' ';
    if (inside && heading && hashes <= level) break;
    if (inside) body.push_back(line);
    if (line == title) inside = true;
  }
  return body;
}

/// The cells of a table row "| a | b |", trimmed; empty for other lines.
inline std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> list;
  if (line.empty() || line[0] != '|') return list;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      list.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return list;
}

}  // namespace kleg::test
