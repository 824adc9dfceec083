/// `kleg sweep`: the sweep of the Python package kleg (tools/python), run by
/// the Python it was built for: the planning happens in its worker processes.
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "command_options.h"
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

Command addSweepCommand(CLI::App& kleg) {
  auto sweep = std::make_shared<SweepArguments>();
  CLI::App* command =
      kleg.add_subcommand("sweep", "plan every combination of a grid of overrides, on cores or a Dask cluster");
  addScenarioOptions(command, sweep->scenario);
  command->add_option("--grid", sweep->grid, "a key and its values, e.g. --grid gait.dt=0.02,0.025")
      ->required()
      ->type_name("KEY=V1,V2,...");
  command->add_option("--solver", sweep->solver, solverChoice(" or ") + " (default: the scenario's)")
      ->type_name("NAME");
  CLI::Option* dask =
      command
          ->add_option_function<std::string>(
              "--dask", [sweep](const std::string& address) { sweep->dask = true, sweep->dask_address = address; },
              "on Dask: the scheduler at ADDRESS, or without one a local cluster of 2 workers")
          ->expected(0, 1)
          ->type_name("ADDRESS");
  // Parsed here, so that 0, -1 and 1.5 are refused as the other sweep refusals are.
  command
      ->add_option_function<std::string>(
          "--workers",
          [sweep](const std::string& text) {
            const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            // More workers than points is as many as points: a huge count is the largest int.
            const long long count = !digits ? 0 : text.size() > 9 ? INT_MAX : std::stoll(text);
            if (count < 1)
              throw CLI::ValidationError("sweep: --workers " + text,
                                         "must be a positive whole number (leave the option out for every core)");
            sweep->workers = static_cast<int>(count);
          },
          "processes, or local Dask workers (default: every core; on a local Dask cluster, 2)")
      ->type_name("N");
  command->add_option("--out", sweep->out, "output folder (default: " + sweep->out + ")")->type_name("DIR");
  command->add_flag("--quiet", sweep->quiet, "no progress bar");
  return {command, [sweep, dask] {
            sweep->dask = sweep->dask || dask->count() > 0;  // --dask with no address calls no function
            return runSweep(*sweep);
          }};
}

}  // namespace kleg::cli
