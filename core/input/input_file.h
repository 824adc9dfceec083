#pragma once
/// Reading an input file whole, with its size checked before its bytes are
/// read, and the reason in words when it cannot be read.

#include <cstddef>
#include <string>

namespace kleg {

struct InputFile {
  std::string text;     ///< the bytes, when problem is empty
  std::string problem;  ///< why it was not read: "does not exist", "is a directory", …
};

/// Reads `path` when it is a regular file of at most `max_bytes`. Devices and
/// pipes are refused: they may never end. `problem` reads after the file's
/// name: "x.yaml is a directory".
InputFile readInputFile(const std::string& path, std::size_t max_bytes);

}  // namespace kleg
