/// `kleg compare`: one scenario through several solvers, or under several
/// models with one solver; one table, and each solution in its own subfolder.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>

#include "command_options.h"
#include "commands.h"
#include "kleg/core/input/error.h"
#include "kleg/core/output/csv_field.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/solution_writer.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg::cli {
namespace {

/// One solve of the comparison.
struct Entry {
  std::string label;   ///< the table's first column: the solver's or the model's name
  std::string solver;
  std::string model;   ///< empty: the scenario's
};

struct Row {
  Entry entry;
  std::string model;   ///< the model solved
  SolverResult result;
  bool refused = false;  ///< did not start: no solution
  double resimulation_error = 0.0;
  bool beyond_tolerance = false;  ///< resimulation_error above solver.tolerance
  double setup_seconds = 0.0;
  std::optional<SolverResult> warm_start;  ///< the point-mass or drawn-swing solve that started it
  std::string warm_start_model, warm_start_swing;  ///< its model and swings
};

/// A solve that ended in `error` before its first iteration never had a plan:
/// SLSQP refusing a problem too large for it, options it cannot use, an
/// evaluation that failed at the initial guess.
bool refused(const SolverResult& result) { return result.status == SolverStatus::kError && result.iterations == 0; }

/// The backend's words on one line.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

void checkModels(const std::vector<std::string>& models) {
  std::vector<std::string> known;
  for (Model model : {Model::centroidal, Model::point_mass, Model::rigid_body}) known.push_back(modelName(model));
  for (const std::string& name : models)
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InputError({"--models", 0}, name, "unknown model (known: " + joined(known, ", ") + ")");
}

/// The solves, in order: one per solver, or one per model when --models names
/// several (with the one solver --solvers names, or the scenario's).
std::vector<Entry> entries(const CompareArguments& arguments) {
  for (const std::string& name : arguments.solvers)
    if (!hasSolver(name)) throw InputError({"--solvers", 0}, name, "unknown solver");
  checkModels(arguments.models);
  std::vector<Entry> list;
  if (arguments.models.size() > 1) {
    const std::string solver = arguments.solvers.empty() ? "" : arguments.solvers.front();
    for (const std::string& model : arguments.models) list.push_back({model, solver, model});
  } else {
    const std::string model = arguments.models.empty() ? "" : arguments.models.front();
    for (const std::string& solver : arguments.solvers.empty() ? solverNames() : arguments.solvers)
      list.push_back({solver, solver, model});
  }
  return list;
}

ScenarioArguments withEntry(ScenarioArguments arguments, const Entry& entry) {
  arguments.overrides.push_back("solver.verbose=false");
  if (!entry.solver.empty()) arguments.overrides.push_back("solver.name=" + entry.solver);
  if (!entry.model.empty()) arguments.overrides.push_back("model=" + entry.model);
  return arguments;
}

/// Solves `entry` on `prepared`, writes its plan into the folder's subfolder
/// named after it, and returns its row.
Row solve(const Entry& entry, PreparedProblem& prepared, OutputFolder& folder) {
  const PlanningProblem& pp = *prepared.problem;
  Row row;
  row.entry = entry;
  row.model = modelName(prepared.scenario->model);
  row.setup_seconds = prepared.setup_seconds;
  SolverOptions options = prepared.scenario->solver;
  if (!entry.solver.empty()) options.name = entry.solver;
  Solves solves = solvePrepared(prepared, options.name, options);
  row.result = std::move(solves.result);
  row.warm_start = std::move(solves.relaxed);
  row.warm_start_model = modelName(warmStartModel(*prepared.scenario));
  row.warm_start_swing = warmStartSwing(*prepared.scenario);
  row.refused = refused(row.result);
  if (row.refused) return row;
  const Plan plan = extractPlan(pp, row.result.x);
  row.resimulation_error = resimulationError(pp, plan);
  row.beyond_tolerance = !(row.resimulation_error <= options.tolerance);
  const std::optional<JointSpacePlan> joints = planJointSpace(pp, plan);
  writePlanFiles(folder, pp, plan, row.result, prepared.setup_seconds, row.warm_start ? &*row.warm_start : nullptr,
                 entry.label, joints ? &*joints : nullptr);
  return row;
}

void printTable(const std::string& first_column, const std::vector<Row>& rows, double tolerance) {
  std::printf("\n%-12s %-15s %6s %10s %18s %12s %13s  %s\n", first_column.c_str(), "status", "iter", "seconds",
              "objective", "violation", "resim error", "message");
  bool flagged = false;
  for (const Row& row : rows) {
    const SolverResult& s = row.result;
    const std::string message = oneLine(s.message);
    if (row.refused) {
      std::printf("%-12s %-15s %6s %10.4f %18s %12s %13s  %s\n", row.entry.label.c_str(), "refused", "-", s.seconds,
                  "-", "-", "-", message.c_str());
      continue;
    }
    flagged = flagged || row.beyond_tolerance;
    std::printf("%-12s %-15s %6d %10.4f %18.10g %12.3e %11.3e %s  %s\n", row.entry.label.c_str(),
                statusName(s.status), s.iterations, s.seconds, s.objective, s.max_violation, row.resimulation_error,
                row.beyond_tolerance ? "*" : " ", message.c_str());
  }
  if (flagged)
    std::printf("* re-simulation error above solver.tolerance %g: integrating the dynamics with the solved forces "
                "and footholds departs from the solved states by more than the tolerance\n",
                tolerance);
}

/// compare.csv and compare.json.
void writeTables(OutputFolder& folder, const std::string& first_column, const std::string& scenario,
                 const std::vector<Row>& rows) {
  std::ostringstream csv;
  csv << first_column << ",status,message,iterations,solve_seconds,objective,max_violation,resimulation_error\n";
  nlohmann::json records = nlohmann::json::array();
  for (const Row& row : rows) {
    const SolverResult& s = row.result;
    const std::string status = row.refused ? "refused" : statusName(s.status);
    char numbers[160];
    if (row.refused)
      std::snprintf(numbers, sizeof numbers, "%d,%.6f,,,", s.iterations, s.seconds);
    else
      std::snprintf(numbers, sizeof numbers, "%d,%.6f,%.12g,%.6e,%.6e", s.iterations, s.seconds, s.objective,
                    s.max_violation, row.resimulation_error);
    csv << csvField(row.entry.label) << "," << csvField(status) << "," << csvField(oneLine(s.message)) << "," << numbers
        << "\n";
    const auto number = [&](double value) { return row.refused ? nlohmann::json() : nlohmann::json(value); };
    records.push_back({{"scenario", scenario},
                       {"solver", s.solver},
                       {"model", row.model},
                       {"status", status},
                       {"converged", s.converged()},
                       {"message", oneLine(s.message)},
                       {"iterations", s.iterations},
                       {"solve_seconds", s.seconds},
                       {"setup_seconds", row.setup_seconds},
                       {"objective", number(s.objective)},
                       {"max_violation", number(s.max_violation)},
                       {"resimulation_error", number(row.resimulation_error)},
                       {"resimulation_within_tolerance", row.refused ? nlohmann::json() : nlohmann::json(!row.beyond_tolerance)},
                       {"solution", row.refused ? nlohmann::json() : nlohmann::json(row.entry.label + "/solution.json")}});
    if (row.warm_start)
      records.back()["warm_start"] = {{"model", row.warm_start_model},
                                      {"swing", row.warm_start_swing},
                                      {"status", statusName(row.warm_start->status)},
                                      {"iterations", row.warm_start->iterations},
                                      {"seconds", row.warm_start->seconds}};
  }
  folder.write("compare.csv", csv.str());
  folder.write("compare.json", records.dump(1) + "\n");
}

/// The figure of a model comparison, over every model that has a solution
/// (tools/plot/kleg_plot.py models); one that is not drawn says so on stderr
/// and leaves the numbers as they are.
void drawModelsFigure(OutputFolder& folder, const std::vector<Row>& rows) {
  std::vector<std::string> labels, solutions;
  for (const Row& row : rows)
    if (!row.refused) {
      labels.push_back(row.entry.label);
      solutions.push_back(folder.staging() + "/" + row.entry.label + "/solution.json");
    }
  if (labels.empty()) return;
  std::vector<std::string> arguments{"models", "--out", folder.staging(), "--labels", joined(labels, ",")};
  arguments.insert(arguments.end(), solutions.begin(), solutions.end());
  if (runPlotScript(arguments, Deadline(), false)) return;
  folder.keepOnlyWritten();
  std::fprintf(stderr, "kleg: compare: the models figure was not drawn; the table and the solutions are written\n");
}

/// Why `solver` does not take the scenario's solver.<section> settings, or
/// empty when it takes them.
std::string refusedSettings(const std::string& solver, SolverOptions options) {
  options.name = solver;
  const RefusedSetting refused = makeSolver(solver)->checkOptions(options);
  if (refused.index < 0) return "";
  const BackendSetting& s = options.backend_settings[refused.index];
  return "solver." + s.section + "." + s.key + ": " + refused.why;
}

}  // namespace

int runCompare(const CompareArguments& arguments) {
  const std::vector<Entry> list = entries(arguments);
  const bool by_model = arguments.models.size() > 1;
  // Without --solvers, every solver of the build that takes the problem: one
  // that refuses it, or the scenario's solver settings, is left out, saying why.
  const bool default_solvers = arguments.solvers.empty() && !by_model;
  checkOutputFolderFor(arguments.out, arguments.scenario);  // before anything is solved
  // Assembled once for a solver comparison, once per model for a model one,
  // all before the first solve, so that bad input stops it with nothing solved.
  // The default solvers are checked against the scenario's own solver.
  std::vector<PreparedProblem> problems;
  for (std::size_t k = 0; k < (by_model ? list.size() : 1); ++k)
    problems.push_back(prepare(
        withEntry(arguments.scenario, default_solvers ? Entry{"", "", list[k].model} : list[k]), arguments.out));
  const Scenario& scenario = *problems.front().scenario;
  if (by_model) {
    std::printf("kleg compare %s with %s; solving ", scenario.name.c_str(), scenario.solver.name.c_str());
  } else {
    const Problem& problem = problems.front().problem->problem;
    std::printf("kleg compare %s: %s model, %d variables, %d constraints; solving with ", scenario.name.c_str(),
                modelName(scenario.model), problem.variableCount(), problem.constraintCount());
  }

  OutputFolder folder(arguments.out);
  std::vector<Row> rows;
  std::vector<std::string> left_out;  ///< "NAME: why"
  bool first = true;
  for (std::size_t k = 0; k < list.size(); ++k) {
    PreparedProblem& prepared = problems[by_model ? k : 0];
    if (default_solvers) {
      const std::string why = refusedSettings(list[k].solver, prepared.scenario->solver);
      if (!why.empty()) {
        left_out.push_back(list[k].label + ": " + why);
        continue;
      }
    }
    std::printf("%s%s", first ? "" : ", ", list[k].label.c_str());
    first = false;
    if (by_model) std::printf(" (%d variables)", prepared.problem->problem.variableCount());
    std::fflush(stdout);
    rows.push_back(solve(list[k], prepared, folder));
    if (default_solvers && rows.back().refused) {
      left_out.push_back(list[k].label + ": " + oneLine(rows.back().result.message));
      rows.pop_back();
    }
  }
  std::printf("\n");
  for (const std::string& why : left_out) std::printf("left out %s\n", why.c_str());
  const bool all_converged = !rows.empty() && std::all_of(rows.begin(), rows.end(), [](const Row& row) {
    return row.result.converged();
  });

  const std::string first_column = by_model ? "model" : "solver";
  printTable(first_column, rows, scenario.solver.tolerance);
  writeTables(folder, first_column, scenario.name, rows);
  std::fflush(stdout);
  if (by_model && arguments.plots) drawModelsFigure(folder, rows);
  for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  return all_converged ? kConverged : kNotConverged;
}

Command addCompareCommand(CLI::App& kleg) {
  auto compare = std::make_shared<CompareArguments>();
  CLI::App* command =
      kleg.add_subcommand("compare", "solve the same scenario with several solvers, or under several models");
  addScenarioOptions(command, compare->scenario);
  command
      ->add_option("--solvers", compare->solvers,
                   "comma-separated solver names (default: every solver that takes the problem, of " +
                       solverChoice(", ") + "; with several --models, the scenario's)")
      ->delimiter(',')
      ->type_name("NAMES");
  command
      ->add_option("--models", compare->models,
                   "comma-separated models to solve the scenario under: point_mass, centroidal, rigid_body "
                   "(default: the scenario's)")
      ->delimiter(',')
      ->type_name("NAMES");
  command->add_option("--out", compare->out, "output folder (default: " + compare->out + ")")->type_name("DIR");
  command->add_flag_callback("--no-plots", [compare] { compare->plots = false; },
                             "skip the figure of a model comparison");
  return {command, [compare] {
            if (compare->solvers.size() > 1 && compare->models.size() > 1) {
              std::cerr << "kleg: compare: --solvers and --models both name several; one of them must name a single "
                           "one (kleg help compare)\n";
              return static_cast<int>(kBadInput);
            }
            return runCompare(*compare);
          }};
}

}  // namespace kleg::cli
