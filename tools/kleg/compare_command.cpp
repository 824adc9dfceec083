/// `kleg compare`: one problem through several solvers, one table.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <optional>
#include <sstream>

#include "commands.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/solution_writer.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg::cli {
namespace {

struct Row {
  SolverResult result;
  double resimulation_error = 0.0;
  std::optional<SolverResult> warm_start;  ///< the point-mass solve first
};

}  // namespace

int runCompare(const CompareArguments& arguments) {
  for (const std::string& name : arguments.solvers)
    if (!hasSolver(name)) throw InputError({"--solvers", 0}, name, "unknown solver");
  ScenarioArguments quiet = arguments.scenario;
  quiet.overrides.push_back("solver.verbose=false");
  checkOutputFolder(arguments.out);  // before anything is solved
  PreparedProblem prepared = prepare(quiet);
  const PlanningProblem& pp = *prepared.problem;
  std::printf("kleg compare %s: %d variables, %d constraints\n", prepared.scenario->name.c_str(),
              pp.problem.variableCount(), pp.problem.constraintCount());

  std::vector<Row> rows;
  bool all_converged = true;
  for (const std::string& name : arguments.solvers) {
    std::printf("  %-12s solving ...\n", name.c_str());
    std::fflush(stdout);
    const Solves solves = solvePrepared(prepared, name, prepared.scenario->solver);
    const SolverResult& result = solves.result;
    const Plan plan = extractPlan(pp, result.x);
    rows.push_back({result, resimulationError(pp, plan), solves.relaxed});
    all_converged = all_converged && result.converged();
    std::printf("  %-12s %s\n", name.c_str(), result.brief().c_str());
    std::fflush(stdout);
  }

  std::ostringstream csv;
  csv << "solver,status,iterations,solve_seconds,objective,max_violation,resimulation_error\n";
  nlohmann::json records = nlohmann::json::array();
  std::printf("\n%-12s %-15s %6s %10s %18s %12s %12s\n", "solver", "status", "iter", "seconds", "objective",
              "violation", "resim error");
  for (const Row& row : rows) {
    const SolverResult& s = row.result;
    const char* status = statusName(s.status);
    std::printf("%-12s %-15s %6d %10.4f %18.10g %12.3e %12.3e\n", s.solver.c_str(), status, s.iterations,
                s.seconds, s.objective, s.max_violation, row.resimulation_error);
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%d,%.6f,%.12g,%.6e,%.6e\n", s.solver.c_str(), status,
                  s.iterations, s.seconds, s.objective, s.max_violation, row.resimulation_error);
    csv << line;
    records.push_back({{"scenario", prepared.scenario->name},
                       {"solver", s.solver},
                       {"status", status},
                       {"converged", s.converged()},
                       {"message", s.message},
                       {"iterations", s.iterations},
                       {"solve_seconds", s.seconds},
                       {"setup_seconds", prepared.setup_seconds},
                       {"objective", s.objective},
                       {"max_violation", s.max_violation},
                       {"resimulation_error", row.resimulation_error}});
    if (row.warm_start)
      records.back()["warm_start"] = {{"model", modelName(Model::point_mass)},
                                      {"status", statusName(row.warm_start->status)},
                                      {"iterations", row.warm_start->iterations},
                                      {"seconds", row.warm_start->seconds}};
  }
  OutputFolder folder(arguments.out);
  folder.write("compare.csv", csv.str());
  folder.write("compare.json", records.dump(1) + "\n");
  for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  return all_converged ? kConverged : kNotConverged;
}

}  // namespace kleg::cli
