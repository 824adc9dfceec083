#pragma once
/// Reading the samples of a heightmap terrain from a file:
/// - CSV: one row of heights [m] per line, separated by commas; blank lines
///   and lines starting with '#' are skipped.
/// - PGM: P2 (ASCII) or P5 (binary, 8-bit when maxval < 256, else 16-bit
///   big-endian), the values being grey levels.
/// Rows are kept in file order: the first row of the file is row 0.

#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"

namespace kleg {

/// Largest grid accepted, to refuse a corrupt header before allocating.
constexpr long long kMaxGridSamples = 1LL << 26;

struct GridSamples {
  enum class Format { csv, pgm };
  Format format = Format::csv;
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  ///< row-major: values[r * cols + c]; heights [m] or grey levels
};

/// Reads `path` as PGM when it starts with P2/P5 or ends in .pgm, else as
/// CSV. Needs at least 2×2 finite samples. Errors are InputError with the key
/// of `file_node`: a file that cannot be read is reported where `file_node`
/// stands in the scenario, a malformed one at its own name and line.
GridSamples readGridSamples(const std::string& path, const ConfigNode& file_node);

}  // namespace kleg
