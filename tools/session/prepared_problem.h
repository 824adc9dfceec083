#pragma once
/// A scenario read the way every kleg command reads it (with plugins and
/// overrides, its inputs kept apart from the output folder) and assembled,
/// with the setup time measured against the run's deadline.

#include <memory>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/tools/session/deadline.h"

namespace kleg::session {

struct ScenarioArguments {
  std::string path;
  std::vector<std::string> overrides;  ///< key=value
  std::vector<std::string> plugins;    ///< --plugin PATH
};

struct PreparedProblem {
  std::shared_ptr<const Scenario> scenario;
  std::unique_ptr<PlanningProblem> problem;
  /// The problem solved first to start this one (solver.warm_start): the
  /// point-mass relaxation, or the plan with drawn swings; null without one.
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

/// Installs the robot layer's derivation for robot.urdf when this build has
/// it (Pinocchio); without it a robot.urdf scenario is refused at that key.
/// loadScenario calls it; a front end that loads scenarios itself calls it
/// first.
void installRobotLayer();

/// Loads plugins, the scenario and overrides; checks the solver name. With
/// `out`, the folder the command replaces, also refuses `out` when it holds
/// an input only the loaded scenario names (checkHoldsNoInput).
std::shared_ptr<Scenario> loadScenario(const ScenarioArguments& arguments, const std::string& out = "");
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

}  // namespace kleg::session
