#include "session.h"

#include <fcntl.h>
#include <signal.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "kleg/core/input/error.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/core/terrain/heightmap_terrain.h"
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
namespace {

/// The run starts when kleg does: loading counts against the time limit.
const std::chrono::steady_clock::time_point kStart = std::chrono::steady_clock::now();

/// [s] what a phase whose time is up still gets, since its limit must be
/// positive: it stops at its first check.
constexpr double kLeastTime = 1e-6;

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", seconds);
  return text;
}

}  // namespace

Deadline::Clock::time_point Deadline::programStart() { return kStart; }

Deadline::Deadline(double time_limit) : limit_(time_limit) {}

Deadline::Deadline(double time_limit, Clock::time_point start) : limit_(time_limit), start_(start) {}

double Deadline::remaining() const {
  return limit_ - std::chrono::duration<double>(Clock::now() - start_).count();
}

double Deadline::solverLimit() const { return std::max(remaining(), kLeastTime); }

std::vector<std::string> inputFiles(const ScenarioArguments& arguments, const Scenario* loaded) {
  std::vector<std::string> files{arguments.path};
  files.insert(files.end(), arguments.plugins.begin(), arguments.plugins.end());
  if (loaded == nullptr) return files;
  files.insert(files.end(), loaded->plugins.begin(), loaded->plugins.end());
  const auto& terrain = loaded->environment.terrain;
  if (terrain && terrain->type() == "heightmap" && loaded->source)
    files.push_back(HeightmapTerrain::filePath((*loaded->source)["environment"]["terrain"]));
  return files;
}

void checkOutputFolderFor(const std::string& out, const ScenarioArguments& arguments) {
  checkHoldsNoInput(out, inputFiles(arguments));
  checkOutputFolder(out);
}

std::shared_ptr<Scenario> loadScenario(const ScenarioArguments& arguments, const std::string& out) {
  for (const std::string& plugin : arguments.plugins) loadPhasePlugin(plugin, SourceLocation{"--plugin", 0});
  auto scenario = std::make_shared<Scenario>(loadScenarioFile(arguments.path, arguments.overrides));
  if (!out.empty()) checkHoldsNoInput(out, inputFiles(arguments, scenario.get()));
  checkSolverName(*scenario);
  return scenario;
}

/// Edits (insertions, deletions, substitutions) that turn `a` into `b`.
static std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nearestName(const std::string& name, const std::vector<std::string>& names) {
  std::string nearest;
  std::size_t best = 3;  // suggest only what is at most two edits away
  for (const std::string& candidate : names)
    if (const std::size_t distance = editDistance(name, candidate); distance < best) best = distance, nearest = candidate;
  return nearest;
}

void checkSolverName(const Scenario& scenario) {
  const SolverOptions& options = scenario.solver;
  if (!hasSolver(options.name)) {
    std::string known;
    for (const auto& name : solverNames()) known += (known.empty() ? "" : ", ") + name;
    throw InputError(scenario.where("solver.name"), "solver.name",
                     "unknown solver '" + options.name + "' (known: " + known + ")");
  }
  // The backend's own settings (solver.<section>.<key>), checked by its adapter.
  const RefusedSetting refused = makeSolver(options.name)->checkOptions(options);
  if (refused.index < 0) return;
  const BackendSetting& s = options.backend_settings[refused.index];
  const std::string nearest = nearestName(s.key, refused.known);
  throw InputError({s.file, s.line}, "solver." + s.section + "." + s.key,
                   refused.why + (nearest.empty() ? "" : " (did you mean " + nearest + "?)"));
}

PreparedProblem prepare(const ScenarioArguments& arguments, const std::string& out) {
  const auto start = Deadline::Clock::now();
  const auto scenario = loadScenario(arguments, out);
  return prepare(scenario, Deadline(scenario->solver.time_limit), start);
}

PreparedProblem prepare(std::shared_ptr<Scenario> scenario, const Deadline& deadline,
                        Deadline::Clock::time_point start) {
  PreparedProblem prepared;
  prepared.deadline = deadline;
  const double planner_limit = scenario->planner.time_limit;
  const bool cut = scenario->planner.enabled && prepared.deadline.remaining() < planner_limit;
  if (cut) scenario->planner.time_limit = prepared.deadline.solverLimit();
  prepared.scenario = scenario;
  try {
    if (scenario->solver.warm_start == "point_mass" && scenario->model != Model::point_mass) {
      std::vector<PlanningProblem> both = assembleModels(prepared.scenario, {Model::point_mass, scenario->model});
      prepared.relaxed = std::make_unique<PlanningProblem>(std::move(both[0]));
      prepared.problem = std::make_unique<PlanningProblem>(std::move(both[1]));
    } else {
      prepared.problem = std::make_unique<PlanningProblem>(assemble(prepared.scenario));
    }
  } catch (const InputError& e) {
    if (!cut || e.key() != "planner") throw;
    throw InputError(scenario->where("solver.time_limit"), "solver.time_limit",
                     "the run's time limit of " + secondsText(prepared.deadline.limit()) +
                         " ran out in the terrain pass, which found no path in the " +
                         secondsText(scenario->planner.time_limit) + " left of planner.time_limit " +
                         secondsText(planner_limit));
  }
  prepared.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return prepared;
}

Solves solvePrepared(PreparedProblem& prepared, const std::string& solver, const SolverOptions& options,
                     const std::function<void(SolverOptions&)>& before_final) {
  Solves solves;
  if (prepared.relaxed) {
    solves.relaxed = makeSolver(solver)->solve(prepared.relaxed->problem, options);
    // The plain guess is the relaxation's own: an unusable relaxed solution
    // (NaN, say) starts the problem from that.
    Problem& problem = prepared.problem->problem;
    const PlanningProblem& relaxed = *prepared.relaxed;
    Eigen::VectorXd guess = problem.initialGuess();
    if (solves.relaxed->usable()) guess = warmStartGuess(relaxed, solves.relaxed->x, *prepared.problem);
    else guess = warmStartGuess(relaxed, relaxed.problem.initialGuess(), *prepared.problem);
    problem.setInitialGuess(guess);
  }
  SolverOptions final_options = options;
  if (before_final) before_final(final_options);
  solves.result = makeSolver(solver)->solve(prepared.problem->problem, final_options);
  return solves;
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

bool runPlotScript(const std::vector<std::string>& arguments, const Deadline& deadline, bool echo) {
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
  if (!(deadline.remaining() > 0.0)) {
    std::cerr << "kleg: plots skipped: the time limit of " << secondsText(deadline.limit()) << " was reached\n";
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
    ::setpgid(0, 0);  // its own group, so the deadline stops its workers too
    close(err[0]);
    dup2(err[1], 2);
    if (!echo) {
      const int null = ::open("/dev/null", O_WRONLY);
      if (null >= 0) ::dup2(null, 1);
    }
    execv(interpreter.c_str(), argv.data());
    _exit(127);
  }
  close(err[1]);
  if (child < 0) {
    close(err[0]);
    std::cerr << "kleg: plots skipped: cannot start " << interpreter << "\n";
    return false;
  }
  ::setpgid(child, child);
  // Read what the script says until it closes stderr, watching the deadline.
  const bool limited = deadline.remaining() < std::numeric_limits<double>::infinity();
  std::string said;
  char buffer[4096];
  bool stopped = false;
  for (;;) {
    pollfd ready{err[0], POLLIN, 0};
    const int polled = ::poll(&ready, 1, limited ? 10 : -1);
    if (polled < 0 && errno != EINTR) break;
    if (polled > 0) {
      const ssize_t got = read(err[0], buffer, sizeof buffer);
      if (got == 0) break;
      if (got < 0 && errno != EINTR) break;
      if (got > 0) said.append(buffer, static_cast<std::size_t>(got));
    }
    if (limited && !(deadline.remaining() > 0.0)) {
      ::kill(-child, SIGKILL);
      stopped = true;
      break;
    }
  }
  close(err[0]);
  std::cerr << said << std::flush;
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) {
      std::cerr << "kleg: plots skipped: lost " << interpreter << "\n";
      return false;
    }
  }
  if (stopped) {
    std::cerr << "kleg: plots stopped: the time limit of " << secondsText(deadline.limit()) << " was reached\n";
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

void drawFigures(OutputFolder& folder, std::vector<std::string> arguments, const Deadline& deadline, bool echo) {
  arguments.insert(arguments.end(), {"--out", folder.staging()});
  if (!runPlotScript(arguments, deadline, echo)) folder.keepOnlyWritten();
}

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names{"com",       "momentum",  "forces", "feet",   "top_view",
                                              "side_view", "orientation", "plan", "layout",
                                              kViewerFigure};
  return names;
}

std::string figureFile(const std::string& name) {
  if (name == kViewerFigure) return "plan.html";
  return name + (name == "plan" ? ".gif" : ".png");
}

}  // namespace kleg::cli
