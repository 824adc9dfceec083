/// `kleg sweep`: the sweep of the Python package kleg (tools/python), run by
/// the Python it was built for: the planning happens in its worker processes.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"

#ifndef KLEG_PYTHON_INTERPRETER
#define KLEG_PYTHON_INTERPRETER ""
#endif
#ifndef KLEG_PYTHON_PATH
#define KLEG_PYTHON_PATH ""
#endif

namespace kleg::cli {

int runSweep(const SweepArguments& arguments) {
  const char* chosen = std::getenv("KLEG_SWEEP_PYTHON");
  const std::string python = chosen ? chosen : KLEG_PYTHON_INTERPRETER;
  if (python.empty() || !std::filesystem::exists(python)) {
    std::cerr << "kleg: sweep: needs the Python module kleg, which this build has not"
              << " (tools/install-deps.sh makes .venv; then configure again, or set KLEG_SWEEP_PYTHON)\n";
    return kBadInput;
  }
  // The module beside the build, unless the interpreter has it installed.
  if (*KLEG_PYTHON_PATH && std::filesystem::is_directory(KLEG_PYTHON_PATH)) {
    const char* path = std::getenv("PYTHONPATH");
    const std::string joined = std::string(KLEG_PYTHON_PATH) + (path && *path ? std::string(":") + path : "");
    ::setenv("PYTHONPATH", joined.c_str(), 1);
  }
  std::vector<std::string> words{python, "-m", "kleg", "sweep", arguments.scenario.path, "--out", arguments.out};
  for (const auto& grid : arguments.grid) words.insert(words.end(), {"--grid", grid});
  for (const auto& item : arguments.scenario.overrides) words.insert(words.end(), {"--set", item});
  for (const auto& plugin : arguments.scenario.plugins) words.insert(words.end(), {"--plugin", plugin});
  if (!arguments.solver.empty()) words.insert(words.end(), {"--solver", arguments.solver});
  if (arguments.dask) words.push_back("--dask");  // with no address after it: a local cluster
  if (!arguments.dask_address.empty()) words.push_back(arguments.dask_address);
  if (arguments.workers > 0) words.insert(words.end(), {"--workers", std::to_string(arguments.workers)});
  if (arguments.quiet) words.push_back("--quiet");
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::cout << std::flush;
  ::execv(python.c_str(), argv.data());
  std::cerr << "kleg: sweep: cannot run " << python << "\n";
  return kBadInput;
}

}  // namespace kleg::cli
