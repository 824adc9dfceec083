/// `kleg check`: validate the scenario and report the problem size and the
/// swing feet of the initial guess; with --derivatives, every block's derivatives against central differences.
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "command_options.h"
#include "commands.h"
#include "kept_until_exit.h"
#include "kleg/core/nlp/derivative_check.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/violation_report.h"

namespace kleg::cli {
namespace {

std::string number(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

/// "at row 17 dynamics, phase 0 stance, t = 0.34 s (l_z), com[52]: analytic 12.5, differences 12.5
/// (random point 2)": where the worst entry of one derivative lies, by block row (or variable) and variable.
std::string worstEntry(const PlanningProblem& pp, const BlockDerivativeCheck& block, const DerivativeError& error,
                       bool hessian) {
  const Problem& problem = pp.problem;
  std::string text = "at ";
  if (hessian) text += problem.variableName(error.row) + ", ";
  else if (block.block != kObjectiveName)
    text += "row " + std::to_string(error.row) + " " + describeRow(pp, block.index, error.row) + ", ";
  text += problem.variableName(error.variable) + ": analytic " + number("%.6g", error.analytic) + ", differences " +
          number("%.6g", error.numeric);
  return text + (error.point == 0 ? " (the guess)" : " (random point " + std::to_string(error.point) + ")");
}

/// The blocks of one name (a block type, split by phase), with the worst of their errors.
struct BlockGroup {
  std::string name;
  int blocks = 0;
  int rows = 0;
  const BlockDerivativeCheck* worst_jacobian = nullptr;
  const BlockDerivativeCheck* worst_hessian = nullptr;
};

std::vector<BlockGroup> groupByName(const DerivativeCheckReport& report) {
  std::vector<BlockGroup> groups;
  for (const BlockDerivativeCheck& block : report.blocks) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const BlockGroup& g) { return g.name == block.block; });
    if (group == groups.end()) group = groups.insert(groups.end(), BlockGroup{block.block, 0, 0, &block, &block});
    ++group->blocks;
    group->rows += block.rows;
    if (block.jacobian.relative > group->worst_jacobian->jacobian.relative) group->worst_jacobian = &block;
    if (block.hessian.relative > group->worst_hessian->hessian.relative) group->worst_hessian = &block;
  }
  return groups;
}

int checkBlockDerivatives(const CheckArguments& arguments, const PlanningProblem& pp) {
  DerivativeCheckOptions options;
  options.random_points = arguments.points;
  options.step = arguments.step;
  const DerivativeCheckReport report = checkDerivatives(pp.problem, options);
  const std::vector<BlockGroup> groups = groupByName(report);
  std::printf("derivatives at the initial guess and %d random points against central differences (step %.3g);\n"
              "error: max |analytic - differences| / (1 + max |differences|) per block, within %.3g to pass\n",
              options.random_points, options.step, options.tolerance);
  std::printf("  %-22s %6s %6s %10s %10s\n", "block", "blocks", "rows", "Jacobian", "Hessian");
  for (const BlockGroup& g : groups)
    std::printf("  %-22s %6d %6d %10.2e %10.2e\n", g.name.c_str(), g.blocks, g.rows,
                g.worst_jacobian->jacobian.relative, g.worst_hessian->hessian.relative);
  std::printf("worst entries:\n");
  for (const BlockGroup& g : groups) {
    const bool objective = g.name == kObjectiveName;
    if (g.worst_jacobian->jacobian.row >= 0)
      std::printf("  %s %s %s\n", g.name.c_str(), objective ? "gradient" : "Jacobian",
                  worstEntry(pp, *g.worst_jacobian, g.worst_jacobian->jacobian, false).c_str());
    if (g.worst_hessian->hessian.row >= 0)
      std::printf("  %s Hessian %s\n", g.name.c_str(),
                  worstEntry(pp, *g.worst_hessian, g.worst_hessian->hessian, true).c_str());
  }
  const BlockDerivativeCheck* worst = report.worst();
  const double largest = worst ? std::max(worst->jacobian.relative, worst->hessian.relative) : 0.0;
  if (report.passed()) {
    std::printf("derivatives: every block within %.3g (worst %.2e, %s)\n", options.tolerance, largest,
                worst ? worst->block.c_str() : "none");
    return kConverged;
  }
  std::printf("derivatives: %s disagrees with its central differences (%.2e > %.3g)\n", worst->block.c_str(),
              largest, options.tolerance);
  return kNotConverged;
}

}  // namespace

int runCheck(const CheckArguments& arguments) {
  PreparedProblem prepared = prepare(arguments.scenario);
  const Scenario& s = *prepared.scenario;
  const PlanningProblem& pp = *prepared.problem;
  std::printf("%s: valid\n", s.file.c_str());
  std::printf("scenario %s: %d legs, mass %.4g kg, horizon %.4g s, dt %.4g s, %d intervals, %zu phases, "
              "%zu contact runs\n",
              s.name.c_str(), s.robot.legCount(), s.robot.mass, s.gait.duration(), s.gait.dt,
              pp.layout.interval_count, s.gait.phases.size(), pp.layout.schedule->runs().size());
  std::printf("terrain %s, solver %s, planner %s\n", s.environment.terrain->type().c_str(), s.solver.name.c_str(),
              s.planner.enabled ? s.planner.planner.c_str() : "off");
  std::printf("problem: %d variables, %d constraints, %d Jacobian nonzeros, %d Hessian nonzeros\n",
              pp.problem.variableCount(), pp.problem.constraintCount(), pp.problem.jacobianPattern().nonZeros(),
              pp.problem.hessianPattern().nonZeros());
  // Where the solve starts the swing feet: a guess outside its box or under the ground shows here.
  const Plan guess = extractPlan(pp, pp.problem.initialGuess());
  if (const std::string swings = swingCheckLine(pp, checkSwings(pp, guess)); !swings.empty())
    std::printf("initial guess: %s", swings.c_str());
  const int status = arguments.derivatives ? checkBlockDerivatives(arguments, pp) : kConverged;
  keepUntilExit(std::move(prepared));
  return status;
}

Command addCheckCommand(CLI::App& kleg) {
  auto check = std::make_shared<CheckArguments>();
  CLI::App* command = kleg.add_subcommand("check", "validate a scenario and report the problem size");
  addScenarioOptions(command, check->scenario);
  command->add_flag("--derivatives", check->derivatives,
                    "also check every block's Jacobian and Hessian against central differences");
  command->add_option("--points", check->points, "random points besides the initial guess (default: 3)")
      ->check(numberWithin(0, 1000))
      ->type_name("N");
  command->add_option("--step", check->step, "central-difference step (default: 1e-06)")
      ->check(numberWithin(1e-12, 0.1))
      ->type_name("H");
  return {command, [check] { return runCheck(*check); }};
}

}  // namespace kleg::cli
