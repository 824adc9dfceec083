/// kleg: plan the motion of a K-legged robot on its centroidal dynamics.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "commands.h"
#include "kleg/core/input/error.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/solvers/solver_registry.h"

namespace {

void addScenarioOptions(CLI::App* command, kleg::cli::ScenarioArguments& arguments) {
  command->add_option("scenario", arguments.path, "scenario file (YAML)")->required();
  command->add_option("--set", arguments.overrides, "override a scenario key, e.g. --set gait.dt=0.01")
      ->type_name("KEY=VALUE");
  command->add_option("--plugin", arguments.plugins, "load a phase-type plugin library")->type_name("PATH");
}

/// "ceres, ipopt or nlopt-slsqp": the solvers this build registered.
std::string solverChoice() {
  const std::vector<std::string> names = kleg::solverNames();
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k)
    text += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace kleg::cli;
  CLI::App app{"kleg: trajectory optimization for robots with any number of legs"};
  app.require_subcommand(1);

  PlanArguments plan;
  CLI::App* plan_command = app.add_subcommand("plan", "plan a scenario and write its outputs and figures");
  addScenarioOptions(plan_command, plan.scenario);
  plan_command->add_option("--solver", plan.solver, solverChoice() + " (default: the scenario's)");
  plan_command->add_option("--out", plan.out, "output folder")->capture_default_str();
  CLI::Option* no_plots = plan_command->add_flag("!--no-plots", plan.plots, "skip the figures");
  plan_command->add_option("--plots", plan.figures, "draw only these figures, e.g. com,forces")
      ->delimiter(',')
      ->check(CLI::IsMember(figureNames()))
      ->excludes(no_plots)
      ->type_name("NAME,...");
  plan_command->add_flag("--quiet", plan.quiet, "no per-iteration progress");

  CompareArguments compare;
  CLI::App* compare_command = app.add_subcommand("compare", "solve the same problem with several solvers");
  addScenarioOptions(compare_command, compare.scenario);
  compare_command->add_option("--solvers", compare.solvers, "comma-separated solver names")
      ->delimiter(',')
      ->capture_default_str();
  compare_command->add_option("--out", compare.out, "output folder")->capture_default_str();

  ScenarioArguments check;
  CLI::App* check_command = app.add_subcommand("check", "validate a scenario and report the problem size");
  addScenarioOptions(check_command, check);

  InspectArguments inspect;
  CLI::App* inspect_command = app.add_subcommand("inspect", "show the variable and constraint layout");
  addScenarioOptions(inspect_command, inspect.scenario);
  inspect_command->add_option("--out", inspect.out, "also write layout.json and the sparsity picture here");
  inspect_command->add_flag("!--no-plots", inspect.plots, "skip the picture");

  std::vector<std::string> list_plugins;
  CLI::App* list_command = app.add_subcommand("list", "registered phase types, gait patterns, terrains, solvers");
  list_command->add_option("--plugin", list_plugins, "load a phase-type plugin library")->type_name("PATH");

  std::string plot_solution, plot_out;
  CLI::App* plot_command = app.add_subcommand("plot", "draw the figures of a solution.json");
  plot_command->add_option("solution", plot_solution, "solution.json")->required()->check(CLI::ExistingFile);
  plot_command->add_option("--out", plot_out, "output folder (default: beside the solution)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other refusal.
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string known;
      for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
        known += (known.empty() ? "" : ", ") + command->get_name();
      message = "unknown command '" + std::string(argv[1]) + "' (one of " + known + ")";
    }
    std::cerr << "kleg: " << message << " (kleg --help for usage)\n";
    return kBadInput;
  }

  try {
    if (*plan_command) return runPlan(plan);
    if (*compare_command) return runCompare(compare);
    if (*check_command) return runCheck(check);
    if (*inspect_command) return runInspect(inspect);
    if (*list_command) return runList(list_plugins);
    if (*plot_command) {
      if (plot_out.empty()) {
        const auto slash = plot_solution.find_last_of('/');
        plot_out = slash == std::string::npos ? "." : plot_solution.substr(0, slash);
      }
      return runPlot(plot_solution, plot_out);
    }
  } catch (const std::exception& e) {
    // Bad input and unusable output folders name what is wrong themselves.
    const bool named = dynamic_cast<const kleg::InputError*>(&e) || dynamic_cast<const kleg::OutputError*>(&e);
    std::cerr << "kleg: " << (named ? "" : "error: ") << e.what() << "\n";
    return kBadInput;
  }
  return kBadInput;
}
