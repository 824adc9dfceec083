#include "session.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "kleg/phases/gait_builder.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/phases/scenario_loader.h"

#ifndef KLEG_PLOT_SCRIPT_SOURCE
#define KLEG_PLOT_SCRIPT_SOURCE ""
#endif
#ifndef KLEG_PLOT_SCRIPT_INSTALLED
#define KLEG_PLOT_SCRIPT_INSTALLED ""
#endif

namespace kleg::cli {

std::shared_ptr<const Scenario> loadScenario(const ScenarioArguments& arguments) {
  for (const std::string& plugin : arguments.plugins) loadPhasePlugin(plugin, SourceLocation{"--plugin", 0});
  auto scenario = std::make_shared<Scenario>(loadScenarioFile(arguments.path, arguments.overrides));
  if (!hasSolver(scenario->solver.name)) {
    std::string known;
    for (const auto& name : solverNames()) known += (known.empty() ? "" : ", ") + name;
    throw InputError(scenario->where("solver.name"), "solver.name",
                     "unknown solver '" + scenario->solver.name + "' (known: " + known + ")");
  }
  return scenario;
}

PreparedProblem prepare(const ScenarioArguments& arguments) {
  const auto start = std::chrono::steady_clock::now();
  PreparedProblem prepared;
  prepared.scenario = loadScenario(arguments);
  prepared.problem = std::make_unique<PlanningProblem>(assemble(prepared.scenario));
  prepared.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return prepared;
}

namespace {

std::string plotScript() {
  if (const char* env = std::getenv("KLEG_PLOT_SCRIPT")) return env;
  for (const char* candidate : {KLEG_PLOT_SCRIPT_INSTALLED, KLEG_PLOT_SCRIPT_SOURCE})
    if (*candidate && std::filesystem::exists(candidate)) return candidate;
  return "";
}

std::string python() {
  if (const char* env = std::getenv("KLEG_PYTHON")) return env;
  return "/usr/bin/python3";  // Debian's, where python3-matplotlib lands
}

}  // namespace

bool runPlotScript(const std::vector<std::string>& arguments) {
  const std::string script = plotScript();
  const std::string interpreter = python();
  if (script.empty()) {
    std::cerr << "kleg: plots skipped: the plotting script kleg_plot.py was not found\n";
    return false;
  }
  if (!std::filesystem::exists(interpreter)) {
    std::cerr << "kleg: plots skipped: " << interpreter << " not found (apt-get install python3-matplotlib)\n";
    return false;
  }
  std::vector<std::string> argv_storage{interpreter, script};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout << std::flush;
  // The script's stderr comes through kleg, so that a failure it does not
  // explain still gets a line.
  int err[2];
  if (pipe(err) != 0) {
    std::cerr << "kleg: plots skipped: cannot start " << interpreter << "\n";
    return false;
  }
  const pid_t child = fork();
  if (child == 0) {
    close(err[0]);
    dup2(err[1], 2);
    execv(interpreter.c_str(), argv.data());
    _exit(127);
  }
  close(err[1]);
  std::string said;
  char buffer[4096];
  for (ssize_t got; (got = read(err[0], buffer, sizeof buffer)) != 0;) {
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) break;
    said.append(buffer, static_cast<std::size_t>(got));
  }
  close(err[0]);
  std::cerr << said << std::flush;
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) < 0) {
    std::cerr << "kleg: plots skipped: cannot start " << interpreter << "\n";
    return false;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    std::cerr << "kleg: plots skipped: cannot run " << interpreter << "\n";
  } else if (said.empty()) {
    std::cerr << "kleg: plots not drawn: " << interpreter << " " << script
              << (WIFEXITED(status) ? " exited with status " + std::to_string(WEXITSTATUS(status))
                                    : " was ended by signal " + std::to_string(WTERMSIG(status)))
              << " and said nothing\n";
  }
  return false;
}

}  // namespace kleg::cli
