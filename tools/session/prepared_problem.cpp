#include "kleg/tools/session/prepared_problem.h"

#include <chrono>
#include <utility>

#include "kleg/core/input/error.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/terrain/heightmap_terrain.h"
#include "kleg/phases/gait_builder.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/tools/session/nearest_name.h"
#ifdef KLEG_WITH_URDF_ROBOTS
#include "kleg/tools/robot/robot_module.h"
#endif

namespace kleg::session {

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

void installRobotLayer() {
#ifdef KLEG_WITH_URDF_ROBOTS
  if (!robotDerivation()) installRobotModule();
#endif
}

std::shared_ptr<Scenario> loadScenario(const ScenarioArguments& arguments, const std::string& out) {
  installRobotLayer();
  for (const std::string& plugin : arguments.plugins) loadPhasePlugin(plugin, SourceLocation{"--plugin", 0});
  auto scenario = std::make_shared<Scenario>(loadScenarioFile(arguments.path, arguments.overrides));
  if (!out.empty()) checkHoldsNoInput(out, inputFiles(arguments, scenario.get()));
  checkSolverName(*scenario);
  return scenario;
}

void checkSolverName(const Scenario& scenario) {
  const SolverOptions& options = scenario.solver;
  if (!hasSolver(options.name)) {
    std::string known;
    for (const auto& name : solverNames()) known += (known.empty() ? "" : ", ") + name;
    throw InputError(scenario.where("solver.name"), "solver.name",
                     "unknown solver '" + options.name + "' (known: " + known + ")");
  }
  // The backend's own settings (solver.<section>.<key>), checked by its
  // adapter; with none its library stays closed until a solve needs it.
  if (options.backend_settings.empty()) return;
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
    } else if (scenario->solver.warm_start == "drawn" && scenario->robot.optimizesSwings()) {
      auto drawn = std::make_shared<Scenario>(*scenario);
      drawn->robot.swing = SwingMode::drawn;
      prepared.relaxed = std::make_unique<PlanningProblem>(assemble(std::move(drawn)));
      prepared.problem = std::make_unique<PlanningProblem>(assemble(prepared.scenario));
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

}  // namespace kleg::session
