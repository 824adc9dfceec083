/// `kleg plan`: terrain pass, assembly, solve, outputs, figures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "kleg/core/output/layout_text.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/solution_writer.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/solvers/solver_registry.h"
#include "viewer_page.h"

namespace kleg::cli {
namespace {

/// plan.html, the 3D viewer of the plan just written; a page that cannot be
/// made is skipped with a message, like a figure.
void writeViewerPage(OutputFolder& folder, bool echo) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const std::string page = viewerPage({readViewedPlan(folder.staging() + "/solution.json")});
    folder.write("plan.html", page);
  } catch (const std::exception& e) {
    std::cerr << "kleg: plots skipped: plan.html: " << e.what() << "\n";
    return;
  }
  if (echo)
    std::printf("  drew %-16s %6.2f s\n", "plan.html",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

int runPlan(const PlanArguments& arguments) {
  ScenarioArguments scenario_arguments = arguments.scenario;
  if (!arguments.solver.empty()) scenario_arguments.overrides.push_back("solver.name=" + arguments.solver);
  if (arguments.quiet) scenario_arguments.overrides.push_back("solver.verbose=false");
  checkOutputFolderFor(arguments.out, scenario_arguments);  // before anything is solved
  PreparedProblem prepared = prepare(scenario_arguments, arguments.out);
  const Scenario& scenario = *prepared.scenario;
  const PlanningProblem& pp = *prepared.problem;
  if (prepared.relaxed)
    std::printf("warm start: the point-mass relaxation first (%d variables, %d constraints)\n",
                prepared.relaxed->problem.variableCount(), prepared.relaxed->problem.constraintCount());
  std::printf("kleg plan %s: %d legs, %d intervals, %d variables, %d constraints (setup %.3f s)\n",
              scenario.name.c_str(), scenario.robot.legCount(), pp.layout.interval_count,
              pp.problem.variableCount(), pp.problem.constraintCount(), prepared.setup_seconds);
  if (pp.terrain_pass && !arguments.quiet) std::printf("%s\n", terrainPassLine(*pp.terrain_pass).c_str());
  std::fflush(stdout);

  SolverOptions options = scenario.solver;
  options.time_limit = prepared.deadline.solverLimit();
  const Deadline& deadline = prepared.deadline;
  const Solves solves = solvePrepared(prepared, options.name, options, [&](SolverOptions& final_options) {
    final_options.time_limit = deadline.solverLimit();
  });
  const SolverResult& result = solves.result;
  if (solves.relaxed) std::printf("\nwarm start (point_mass): %s\n", solves.relaxed->brief().c_str());
  const Plan plan = extractPlan(pp, result.x);
  OutputFolder folder(arguments.out, prepared.deadline.remaining());
  writePlanFiles(folder, pp, plan, result, prepared.setup_seconds, solves.relaxed ? &*solves.relaxed : nullptr);

  std::printf("\n%s\n", result.brief().c_str());
  if (!result.converged())
    std::printf("NOT CONVERGED (%s): %s; outputs are marked status \"%s\"\n", statusName(result.status),
                result.message.c_str(), statusName(result.status));
  std::printf("%s", violationText(pp, reportViolations(pp, result.x)).c_str());
  std::printf("objective terms: lin_mom %.6g, ang_mom %.6g, force %.6g, foothold %.6g", plan.objective_terms.at("lin_mom"),
              plan.objective_terms.at("ang_mom"), plan.objective_terms.at("force"), plan.objective_terms.at("foothold"));
  if (const auto term = plan.objective_terms.find("orientation"); term != plan.objective_terms.end())
    std::printf(", orientation %.6g", term->second);
  std::printf("; re-simulation error %.3e\n", resimulationError(pp, plan));
  std::fflush(stdout);
  if (arguments.plots) {
    // The viewer page is kleg's own; the other figures are the plotting script's.
    const auto& figures = arguments.figures;
    const bool all = figures.empty();
    std::string only;
    for (const std::string& name : figures)
      if (name != kViewerFigure) only += (only.empty() ? "" : ",") + name;
    if (all || std::find(figures.begin(), figures.end(), kViewerFigure) != figures.end())
      writeViewerPage(folder, !arguments.quiet);
    if (all || !only.empty()) {
      std::vector<std::string> plot{folder.staging() + "/solution.json", "--layout", folder.staging() + "/layout.json"};
      if (!all) plot.insert(plot.end(), {"--only", only});
      if (!arguments.quiet) plot.push_back("--progress");
      drawFigures(folder, plot, prepared.deadline, !arguments.quiet);
    }
  }
  for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  return result.converged() ? kConverged : kNotConverged;
}

int runPlot(const std::string& solution, const std::string& out) {
  // layout.json, which kleg plan writes beside solution.json, gives layout.png.
  const std::filesystem::path layout = std::filesystem::path(solution).parent_path() / "layout.json";
  std::vector<std::string> arguments{solution, "--out", out, "--progress"};
  std::vector<std::string> inputs{solution};
  if (std::filesystem::is_regular_file(layout)) {
    arguments.insert(arguments.end(), {"--layout", layout.string()});
    inputs.push_back(layout.string());
  }
  // Each figure replaces its file in `out`: none may be an input.
  for (const std::string& figure : figureNames())
    checkNotAnInput((std::filesystem::path(out) / figureFile(figure)).string(), inputs);
  // The 3D page too, as kleg plan writes it beside the figures: read and
  // made first, so that a solution it refuses leaves no figure behind.
  const std::string page = viewerPage({readViewedPlan(solution)});
  if (!runPlotScript(arguments, Deadline(), true)) return kBadInput;
  writePageFile((std::filesystem::path(out) / "plan.html").string(), page, 1);
  return kConverged;
}

}  // namespace kleg::cli
