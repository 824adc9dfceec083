#pragma once
/// What every `kleg` subcommand shares: reading a scenario with plugins and
/// overrides, assembling it with the setup time measured, and the exit codes.

#include <memory>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg::cli {

/// SPEC section 7.
enum ExitCode { kConverged = 0, kNotConverged = 1, kBadInput = 2 };

struct ScenarioArguments {
  std::string path;
  std::vector<std::string> overrides;  ///< key=value
  std::vector<std::string> plugins;    ///< --plugin PATH
};

struct PreparedProblem {
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<PlanningProblem> problem;
  double setup_seconds = 0.0;  ///< loading, terrain pass, assembly
};

/// Loads plugins, the scenario and overrides; checks the solver name.
std::shared_ptr<const Scenario> loadScenario(const ScenarioArguments& arguments);
/// loadScenario, then the terrain pass and assembly.
PreparedProblem prepare(const ScenarioArguments& arguments);

/// Draws the figures of a solution with matplotlib (tools/plot/kleg_plot.py).
/// Returns false (with a message on stderr) when plotting is not possible.
bool runPlotScript(const std::vector<std::string>& arguments);

}  // namespace kleg::cli
