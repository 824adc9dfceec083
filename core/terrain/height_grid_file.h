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

struct GridSamples {
  enum class Format { csv, pgm };
  Format format = Format::csv;
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  ///< row-major: values[r * cols + c]; heights [m] or grey levels
};

/// Reads `path` as PGM when it starts with P2/P5 or ends in .pgm, else as
/// CSV. The file has at most limits::kHeightmapBytes and limits::kGridSamples
/// samples, at least 2×2; a CSV value times `csv_scale` is a height within
/// ±limits::kCoordinate. Errors are InputError with the key of `file_node`: a
/// file that cannot be read is reported where `file_node` stands in the
/// scenario, a malformed one at its own name and line.
GridSamples readGridSamples(const std::string& path, const ConfigNode& file_node, double csv_scale = 1.0);

/// The samples in `data`, the bytes of the file `path`, with the errors of
/// readGridSamples naming `path` and `key`.
GridSamples parseGridSamples(const std::string& data, const std::string& path, const std::string& key,
                             double csv_scale = 1.0);

}  // namespace kleg
