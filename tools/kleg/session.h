#pragma once
/// What every `kleg` subcommand shares: reading a scenario with plugins and
/// overrides, assembling it with the setup time measured, the run's deadline,
/// the figures and the exit codes.

#include <chrono>
#include <functional>
#include <limits>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/output/output_folder.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/solve/solver_options.h"
#include "kleg/core/solve/solver_result.h"

namespace kleg::cli {

/// docs/cli.md.
enum ExitCode { kConverged = 0, kNotConverged = 1, kBadInput = 2 };

struct ScenarioArguments {
  std::string path;
  std::vector<std::string> overrides;  ///< key=value
  std::vector<std::string> plugins;    ///< --plugin PATH
};

/// The run's one deadline: solver.time_limit counted from the start of kleg.
/// The terrain pass, the solve and the figures each get what remains.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;  ///< none
  /// `time_limit` counted from the start of the program.
  explicit Deadline(double time_limit);
  /// `time_limit` counted from `start`: a program that plans many times.
  Deadline(double time_limit, Clock::time_point start);

  double limit() const { return limit_; }  ///< [s], infinite for none
  double remaining() const;                ///< [s], infinite for none
  /// solver.time_limit for the solve: what remains, but positive.
  double solverLimit() const;

 private:
  double limit_ = std::numeric_limits<double>::infinity();
  Clock::time_point start_ = programStart();
  static Clock::time_point programStart();
};

struct PreparedProblem {
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<PlanningProblem> problem;
  /// The point-mass relaxation solved first (solver.warm_start); null without one.
  std::unique_ptr<PlanningProblem> relaxed;
  double setup_seconds = 0.0;  ///< loading, terrain pass, assembly
  Deadline deadline;
};

/// The files a scenario command reads: the scenario and the plugins given,
/// and once it is loaded the plugins it lists and the heightmap it names.
std::vector<std::string> inputFiles(const ScenarioArguments& arguments, const Scenario* loaded = nullptr);

/// Before a command that replaces the folder `out` loads anything: `out`
/// holds neither the scenario nor a plugin (checkHoldsNoInput) and can be
/// replaced (checkOutputFolder); otherwise OutputError.
void checkOutputFolderFor(const std::string& out, const ScenarioArguments& arguments);

/// Loads plugins, the scenario and overrides; checks the solver name. With
/// `out`, the folder the command replaces, also refuses `out` when it holds
/// an input only the loaded scenario names (checkHoldsNoInput).
std::shared_ptr<Scenario> loadScenario(const ScenarioArguments& arguments, const std::string& out = "");
/// The name of `names` at most two edits from `name` (the nearest), or ""
/// when none is: for "did you mean ...?".
std::string nearestName(const std::string& name, const std::vector<std::string>& names);
/// An InputError at solver.name unless this build has that solver, or at
/// the first solver.<section>.<key> setting its adapter refuses.
void checkSolverName(const Scenario& scenario);
/// loadScenario (with `out`), then the terrain pass (within the deadline) and assembly.
PreparedProblem prepare(const ScenarioArguments& arguments, const std::string& out = "");
/// The terrain pass (within `deadline`) and assembly of a loaded scenario,
/// which it may change (planner.time_limit cut to the deadline);
/// setup_seconds counts from `start`.
PreparedProblem prepare(std::shared_ptr<Scenario> scenario, const Deadline& deadline,
                        Deadline::Clock::time_point start);

/// A solve of the prepared problem and, with a warm start, of the relaxation before it.
struct Solves {
  SolverResult result;                  ///< the scenario's model
  std::optional<SolverResult> relaxed;  ///< the point-mass solve that started it
};

/// Solves the relaxation (when prepared) with `options`, starts the problem
/// from its solution and solves it; `before_final` adjusts the options of the
/// final solve (a deadline that shrank meanwhile), if given.
Solves solvePrepared(PreparedProblem& prepared, const std::string& solver, const SolverOptions& options,
                     const std::function<void(SolverOptions&)>& before_final = {});

/// Draws figures with matplotlib (tools/plot/kleg_plot.py) into the folder
/// the arguments name, killing the script at the deadline; `echo` passes on
/// the paths it prints. Returns false (with a message on stderr) when the
/// figures were not all drawn.
bool runPlotScript(const std::vector<std::string>& arguments, const Deadline& deadline, bool echo);

/// runPlotScript into the staging folder (`--out` added); figures that were
/// not all drawn are dropped, so the folder has all of them or none.
void drawFigures(OutputFolder& folder, std::vector<std::string> arguments, const Deadline& deadline,
                 bool echo = false);

/// The figure name of plan.html, the 3D viewer page that kleg writes itself.
inline constexpr const char* kViewerFigure = "view";

/// The figures of `kleg plan --plots` by name: those kleg_plot.py draws, by
/// file stem (com for com.png, plan for plan.gif), and kViewerFigure.
const std::vector<std::string>& figureNames();
/// The file a figure of figureNames() is drawn into: com.png, plan.gif, plan.html.
std::string figureFile(const std::string& name);

}  // namespace kleg::cli
