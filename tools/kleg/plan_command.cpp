/// `kleg plan`: terrain pass, assembly, solve, outputs, figures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <utility>

#include "command_options.h"
#include "commands.h"
#include "kept_until_exit.h"
#include "kleg/core/output/layout_text.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/solution_writer.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/solvers/solver_registry.h"
#include "viewer_page.h"

namespace kleg::cli {
namespace {

/// plan.html, the 3D viewer of the plan just written; a page that cannot be
/// made is skipped with a message, like a figure. Returns whether it was
/// written, and its seconds.
bool writeViewerPage(OutputFolder& folder, bool echo, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const std::string page = viewerPage({readViewedPlan(folder.staging() + "/solution.json")});
    folder.write("plan.html", page);
  } catch (const std::exception& e) {
    std::cerr << "kleg: plots skipped: plan.html: " << e.what() << "\n";
    return false;
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (echo) std::printf("  drew %-16s %6.2f s\n", "plan.html", seconds);
  return true;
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
    std::printf("warm start: %s first (%d variables, %d constraints)\n",
                scenario.solver.warm_start == "drawn" ? "the plan with drawn swings" : "the point-mass relaxation",
                prepared.relaxed->problem.variableCount(), prepared.relaxed->problem.constraintCount());
  std::printf("kleg plan %s: %d legs, %d intervals, %d variables, %d constraints (setup %.3f s)\n",
              scenario.name.c_str(), scenario.robot.legCount(), pp.layout.interval_count,
              pp.problem.variableCount(), pp.problem.constraintCount(), prepared.setup_seconds);
  if (pp.terrain_pass && !arguments.quiet) std::printf("%s\n", terrainPassLine(*pp.terrain_pass).c_str());
  std::fflush(stdout);

  SolverOptions options = scenario.solver;
  options.time_limit = prepared.deadline.solverLimit();
  const Deadline& deadline = prepared.deadline;
  const auto before_final = [&](SolverOptions& final_options) { final_options.time_limit = deadline.solverLimit(); };
  Solves solves = solvePrepared(prepared, options.name, options, before_final);
  SolverOptions elastic = options;
  before_final(elastic);
  diagnoseSolve(prepared, solves, options.name, elastic);
  const SolverResult& result = solves.result;
  if (solves.relaxed)
    std::printf("\nwarm start (%s, %s swings): %s\n", modelName(warmStartModel(scenario)), warmStartSwing(scenario),
                solves.relaxed->brief().c_str());
  const Plan plan = extractPlan(pp, result.x);
  const std::optional<JointSpacePlan> joints = planJointSpace(pp, plan);
  OutputFolder folder(arguments.out, prepared.deadline.remaining());
  const Diagnosis* diagnosis = solves.diagnosis ? &*solves.diagnosis : nullptr;
  const PlanReadings readings = writePlanFiles(folder, pp, plan, result, prepared.setup_seconds,
                                               solves.relaxed ? &*solves.relaxed : nullptr, "",
                                               joints ? &*joints : nullptr, diagnosis);

  std::printf("\n%s\n", result.brief().c_str());
  if (!result.converged())
    std::printf("NOT CONVERGED (%s): %s; outputs are marked status \"%s\"\n", statusName(result.status),
                result.message.c_str(), statusName(result.status));
  std::printf("%s", violationText(pp, readings.violations).c_str());
  if (diagnosis) std::printf("%s", diagnosisText(*diagnosis).c_str());
  std::printf("objective terms: lin_mom %.6g, ang_mom %.6g, force %.6g, foothold %.6g", plan.objective_terms.at("lin_mom"),
              plan.objective_terms.at("ang_mom"), plan.objective_terms.at("force"), plan.objective_terms.at("foothold"));
  for (const char* name : {"orientation", "swing"})
    if (const auto term = plan.objective_terms.find(name); term != plan.objective_terms.end())
      std::printf(", %s %.6g", name, term->second);
  std::printf("; re-simulation error %.3e\n", readings.resimulation_error);
  std::printf("%s", swingCheckLine(pp, checkSwings(pp, plan)).c_str());
  if (joints) std::printf("%s", jointSpaceSummary(*joints, checkJointSpace(*joints)).c_str());
  std::fflush(stdout);
  if (arguments.plots) {
    // The viewer page is kleg's own; the other figures are the plotting script's.
    const auto& figures = arguments.figures;
    const bool all = figures.empty();
    std::string only;
    for (const std::string& name : figures)
      if (name != kViewerFigure) only += (only.empty() ? "" : ",") + name;
    double page_seconds = 0.0;
    const bool page = (all || std::find(figures.begin(), figures.end(), kViewerFigure) != figures.end()) &&
                      writeViewerPage(folder, !arguments.quiet, page_seconds);
    if (all || !only.empty()) {
      std::vector<std::string> plot{folder.staging() + "/solution.json", "--layout", folder.staging() + "/layout.json"};
      if (!all) plot.insert(plot.end(), {"--only", only});
      // The script's closing line "figures: N drawn in S s" counts plan.html too.
      if (!arguments.quiet)
        plot.insert(plot.end(), {"--progress", "--drawn-before", page ? "1" : "0", std::to_string(page_seconds)});
      drawFigures(folder, plot, prepared.deadline, !arguments.quiet);
    } else if (page && !arguments.quiet) {
      std::printf("figures: 1 drawn in %.2f s\n", page_seconds);
    }
  }
  for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  const int status = result.converged() ? kConverged : kNotConverged;
  keepUntilExit(std::move(prepared));
  keepUntilExit(std::move(solves));
  return status;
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
  // made first, so that a solution it refuses leaves no figure behind, and
  // counted in the script's closing line.
  const auto start = std::chrono::steady_clock::now();
  const std::string page = viewerPage({readViewedPlan(solution)});
  const double page_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  arguments.insert(arguments.end(), {"--drawn-before", "1", std::to_string(page_seconds)});
  if (!runPlotScript(arguments, Deadline(), true)) return kBadInput;
  writePageFile((std::filesystem::path(out) / "plan.html").string(), page, 1);
  return kConverged;
}

namespace {

/// Figure names of `plan`, comma-separated, else why not; unlike
/// CLI::IsMember, it adds no "{a,b,…}" to the help text.
CLI::Validator figureNameCheck() {
  return CLI::Validator(
      [](std::string& list) {
        const std::vector<std::string> known = figureNames();
        for (const std::string& name : splitList(list)) {
          if (std::find(known.begin(), known.end(), name) != known.end()) continue;
          std::string names;
          for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
          return "'" + name + "' is not a figure (one of " + names + ")";
        }
        return std::string();
      },
      "");
}

}  // namespace

Command addPlanCommand(CLI::App& kleg) {
  auto plan = std::make_shared<PlanArguments>();
  CLI::App* command = kleg.add_subcommand("plan", "plan a scenario and write its outputs and figures");
  addScenarioOptions(command, plan->scenario);
  command->add_option("--solver", plan->solver, solverChoice(" or ") + " (default: the scenario's)")
      ->type_name("NAME");
  command->add_option("--out", plan->out, "output folder (default: " + plan->out + ")")->type_name("DIR");
  // Flags set through callbacks: CLI11 would print a bound flag's default as "{false}".
  CLI::Option* no_plots = command->add_flag_callback("--no-plots", [plan] { plan->plots = false; }, "skip the figures");
  // One text split here: a delimited vector option would show "NAME ..." in the help.
  CLI::Option* some_plots =
      command
          ->add_option_function<std::string>(
              "--plots", [plan](const std::string& list) { plan->figures = splitList(list); },
              "draw only these figures, e.g. com,forces")
          ->check(figureNameCheck())
          ->type_name("NAME,...");
  command->add_flag("--quiet", plan->quiet, "no per-iteration progress");
  // Checked here, not with CLI11's excludes(), which would clutter the help.
  command->parse_complete_callback([no_plots, some_plots] {
    if (*no_plots && *some_plots) throw CLI::ExcludesError("--plots", "--no-plots");
  });
  return {command, [plan] { return runPlan(*plan); }};
}

Command addPlotCommand(CLI::App& kleg) {
  auto solution = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* command = kleg.add_subcommand("plot", "draw the figures of a solution.json");
  command->add_option("solution", *solution, "solution.json")->required()->check(CLI::ExistingFile)->type_name("FILE");
  command->add_option("--out", *out, "output folder (default: beside the solution)")->type_name("DIR");
  return {command, [solution, out] {
            const auto slash = solution->find_last_of('/');
            return runPlot(*solution, !out->empty()           ? *out
                                      : slash == std::string::npos ? "."
                                                                   : solution->substr(0, slash));
          }};
}

}  // namespace kleg::cli
