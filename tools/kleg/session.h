#pragma once
/// What every `kleg` subcommand shares: reading a scenario with plugins and
/// overrides, assembling it with the setup time measured, the run's deadline,
/// the figures and the exit codes.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/output/output_folder.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"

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
  Deadline() = default;  ///< none
  explicit Deadline(double time_limit);

  double limit() const { return limit_; }  ///< [s], infinite for none
  double remaining() const;                ///< [s], infinite for none
  /// solver.time_limit for the solve: what remains, but positive.
  double solverLimit() const;

 private:
  double limit_ = std::numeric_limits<double>::infinity();
};

struct PreparedProblem {
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<PlanningProblem> problem;
  double setup_seconds = 0.0;  ///< loading, terrain pass, assembly
  Deadline deadline;
};

/// Loads plugins, the scenario and overrides; checks the solver name.
std::shared_ptr<Scenario> loadScenario(const ScenarioArguments& arguments);
/// loadScenario, then the terrain pass (within the deadline) and assembly.
PreparedProblem prepare(const ScenarioArguments& arguments);

/// Draws figures with matplotlib (tools/plot/kleg_plot.py) into the folder
/// the arguments name, killing the script at the deadline; `echo` passes on
/// the paths it prints. Returns false (with a message on stderr) when the
/// figures were not all drawn.
bool runPlotScript(const std::vector<std::string>& arguments, const Deadline& deadline, bool echo);

/// runPlotScript into the staging folder (`--out` added); figures that were
/// not all drawn are dropped, so the folder has all of them or none.
void drawFigures(OutputFolder& folder, std::vector<std::string> arguments, const Deadline& deadline,
                 bool echo = false);

/// The figures kleg_plot.py draws, by file stem (com for com.png, plan for
/// plan.gif), for `kleg plan --plots`.
const std::vector<std::string>& figureNames();

}  // namespace kleg::cli
