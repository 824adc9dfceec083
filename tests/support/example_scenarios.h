#pragma once
/// The example scenarios as the tests that run every one of them see them.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/robot_layer.h"

namespace kleg::test {

/// The override that gives the terrain pass's planner time to spare. The
/// examples' limits suit an idle machine; an instrumented build on a loaded
/// one can need more. Their planner, RRTConnect, stops at its first path, so
/// an idle run takes no longer.
inline const std::string kUnhurriedPlanner = "planner.time_limit=60";

/// Every example this build can load, sorted by name.
inline std::vector<std::filesystem::path> loadableExamples() {
  std::vector<std::filesystem::path> examples;
  for (const auto& entry : std::filesystem::directory_iterator(KLEG_EXAMPLES_DIR))
    if (entry.path().extension() == ".yaml" && loadableHere(entry.path())) examples.push_back(entry.path());
  std::sort(examples.begin(), examples.end());
  return examples;
}

}  // namespace kleg::test
