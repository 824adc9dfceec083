#pragma once
/// Reads back the line that states how the swing feet lie (swingCheckLine).

#include <optional>
#include <regex>
#include <string>

namespace kleg::test {

/// The figures of a "swing feet (…)" line, signed as SwingCheck's are.
struct SwingLineFigures {
  double reach = 0.0;      ///< > 0 beyond the reach box, ≤ 0 inside it
  double clearance = 0.0;  ///< < 0 below the terrain
};

/// The figures of the first swing line in `text`, if it has one.
inline std::optional<SwingLineFigures> swingLineFigures(const std::string& text) {
  static const std::regex line(
      R"(swing feet \((?:drawn|optimized)\), \d+ knots: )"
      R"((?:up to (\S+) m beyond the reach box|inside the reach box by at least (\S+) m) \(\S+, t = \S+ s\), )"
      R"((?:at least (\S+) m above|down to (\S+) m below) the terrain \(\S+, t = \S+ s\))");
  std::smatch m;
  if (!std::regex_search(text, m, line)) return std::nullopt;
  return SwingLineFigures{m[1].matched ? std::stod(m[1]) : -std::stod(m[2]),
                          m[3].matched ? std::stod(m[3]) : -std::stod(m[4])};
}

}  // namespace kleg::test
