#pragma once
/// Output files are written whole or not at all: to a temporary file in the
/// same folder, flushed, then renamed over the target, so an interrupted run
/// never leaves a truncated solution.json.

#include <string>

namespace kleg {

/// Throws std::runtime_error naming the path when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Creates the folder and its parents; throws std::runtime_error on failure.
void makeDirectories(const std::string& path);

}  // namespace kleg
