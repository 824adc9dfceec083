#pragma once
/// Runs tools/ci/layers.sh, the include check, and reads what it prints.

#include <sys/wait.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "support/run_kleg.h"

namespace kleg::test {

struct LayerCheck {
  int status = -1;     ///< exit status; -1 when ended by a signal
  std::string output;  ///< stdout and stderr
};

/// layers.sh with `arguments`, already quoted for the shell.
inline LayerCheck runLayers(const std::string& arguments) {
  const std::string command = "bash '" KLEG_SOURCE_DIR "/tools/ci/layers.sh' " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + command);
  LayerCheck check;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) check.output.append(buffer, n);
  const int status = ::pclose(pipe);
  check.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return check;
}

/// Core's folders as layers.sh orders them, lowest first ("input", ...).
inline std::vector<std::string> coreFolders() { return lines(runLayers("--order").output); }

/// The includes between core's folders of the real tree (layers.sh --core),
/// as (from, to) folder names without "core/".
inline std::vector<std::pair<std::string, std::string>> coreFolderEdges() {
  std::vector<std::pair<std::string, std::string>> edges;
  bool in_core = false;
  for (const std::string& line : lines(runLayers("--core").output)) {
    if (line == "between core's folders:") in_core = true;
    else if (in_core && line.rfind("layers:", 0) != 0) {
      const std::size_t from = line.find("core/"), arrow = line.find(" -> core/");
      if (from == std::string::npos || arrow == std::string::npos) continue;
      edges.emplace_back(line.substr(from + 5, arrow - from - 5), line.substr(arrow + 9));
    }
  }
  return edges;
}

}  // namespace kleg::test
