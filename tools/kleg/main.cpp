/// kleg: plan the motion of a K-legged robot on its centroidal dynamics.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <string>

#include "commands.h"
#include "kleg/core/input/error.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/solvers/solver_registry.h"

namespace {

#ifndef KLEG_VERSION
#define KLEG_VERSION "unknown"
#endif

void addScenarioOptions(CLI::App* command, kleg::cli::ScenarioArguments& arguments) {
  command->add_option("scenario", arguments.path, "scenario file (YAML)")->required()->type_name("FILE");
  command->add_option("--set", arguments.overrides, "override a scenario key, e.g. --set gait.dt=0.01")
      ->type_name("KEY=VALUE");
  command->add_option("--plugin", arguments.plugins, "load a phase-type plugin library")->type_name("PATH");
}

/// "ceres, ipopt or nlopt-slsqp": the solvers this build registered.
std::string solverChoice(const char* last_separator) {
  const std::vector<std::string> names = kleg::solverNames();
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k)
    text += (k == 0 ? "" : k + 1 == names.size() ? last_separator : ", ") + names[k];
  return text;
}

/// Edits (insertions, deletions, substitutions) that turn `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<CLI::App*> commands(CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

/// "plan, compare, mpc, check, inspect, list, plot, view, sweep, help".
std::string commandList(CLI::App& app) {
  std::string known;
  for (const CLI::App* command : commands(app)) known += (known.empty() ? "" : ", ") + command->get_name();
  return known;
}

/// "unknown command 'plann' (did you mean plan?); the commands are plan, ...".
std::string unknownCommand(CLI::App& app, const std::string& name) {
  std::string nearest;
  std::size_t best = 3;  // suggest only what is at most two edits away
  for (const CLI::App* command : commands(app)) {
    const std::size_t distance = editDistance(name, command->get_name());
    if (distance < best) best = distance, nearest = command->get_name();
  }
  return "unknown command '" + name + "'" + (nearest.empty() ? "" : " (did you mean " + nearest + "?)") +
         "; the commands are " + commandList(app);
}

/// A figure name of `plan`, else why not; unlike CLI::IsMember, it adds no
/// "{a,b,…}" to the help text.
std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = list.find(',', start)) != std::string::npos; start = comma + 1)
    items.push_back(list.substr(start, comma - start));
  items.push_back(list.substr(start));
  return items;
}

/// Figure names of `plan`, comma-separated, else why not; unlike
/// CLI::IsMember, it adds no "{a,b,…}" to the help text.
CLI::Validator figureNameCheck() {
  return CLI::Validator(
      [](std::string& list) {
        const std::vector<std::string> known = kleg::cli::figureNames();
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

int main(int argc, char** argv) {
  using namespace kleg::cli;
  // The name is set, so that help shows "kleg", not the path it was run by.
  CLI::App app{"kleg: trajectory optimization for robots with any number of legs", "kleg"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "kleg " KLEG_VERSION, "print the version and exit");
  app.footer("kleg help COMMAND (or kleg COMMAND --help) shows the options of a command.");

  PlanArguments plan;
  CLI::App* plan_command = app.add_subcommand("plan", "plan a scenario and write its outputs and figures");
  addScenarioOptions(plan_command, plan.scenario);
  plan_command->add_option("--solver", plan.solver, solverChoice(" or ") + " (default: the scenario's)")
      ->type_name("NAME");
  plan_command->add_option("--out", plan.out, "output folder (default: " + plan.out + ")")->type_name("DIR");
  // Flags set through callbacks: CLI11 would print a bound flag's default as "{false}".
  CLI::Option* no_plots =
      plan_command->add_flag_callback("--no-plots", [&plan] { plan.plots = false; }, "skip the figures");
  // One text split here: a delimited vector option would show "NAME ..." in the help.
  CLI::Option* some_plots =
      plan_command
          ->add_option_function<std::string>(
              "--plots", [&plan](const std::string& list) { plan.figures = splitList(list); },
              "draw only these figures, e.g. com,forces")
          ->check(figureNameCheck())
          ->type_name("NAME,...");
  plan_command->add_flag("--quiet", plan.quiet, "no per-iteration progress");

  CompareArguments compare;
  CLI::App* compare_command =
      app.add_subcommand("compare", "solve the same scenario with several solvers, or under several models");
  addScenarioOptions(compare_command, compare.scenario);
  compare_command
      ->add_option("--solvers", compare.solvers,
                   "comma-separated solver names (default: every solver, " + solverChoice(", ") +
                       "; with several --models, the scenario's)")
      ->delimiter(',')
      ->type_name("NAMES");
  compare_command
      ->add_option("--models", compare.models,
                   "comma-separated models to solve the scenario under: point_mass, centroidal, rigid_body "
                   "(default: the scenario's)")
      ->delimiter(',')
      ->type_name("NAMES");
  compare_command->add_option("--out", compare.out, "output folder (default: " + compare.out + ")")->type_name("DIR");
  compare_command->add_flag_callback("--no-plots", [&compare] { compare.plots = false; },
                                     "skip the figure of a model comparison");

  MpcArguments mpc;
  CLI::App* mpc_command =
      app.add_subcommand("mpc", "replan in closed loop against a simulated robot, pushes and all");
  addScenarioOptions(mpc_command, mpc.scenario);
  mpc_command->add_option("--solver", mpc.solver, solverChoice(" or ") + " (default: the scenario's)")
      ->type_name("NAME");
  mpc_command->add_option("--horizon", mpc.horizon, "the receding window [s] (default: 0.6)")->type_name("H");
  mpc_command->add_option("--rate", mpc.rate, "ticks per second; 1/rate a whole number of gait.dt (default: 1/dt)")
      ->type_name("HZ");
  mpc_command->add_option("--out", mpc.out, "output folder (default: " + mpc.out + ")")->type_name("DIR");
  mpc_command->add_flag("--quiet", mpc.quiet, "no per-tick progress");
  mpc_command->add_flag_callback("--no-plots", [&mpc] { mpc.plots = false; }, "skip the figures");

  CheckArguments check;
  CLI::App* check_command = app.add_subcommand("check", "validate a scenario and report the problem size");
  addScenarioOptions(check_command, check.scenario);
  check_command->add_flag("--derivatives", check.derivatives,
                          "also check every block's Jacobian and Hessian against central differences");
  check_command
      ->add_option("--points", check.points, "random points besides the initial guess (default: 3)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  check_command->add_option("--step", check.step, "central-difference step (default: 1e-06)")
      ->check(CLI::Range(1e-12, 0.1))
      ->type_name("H");

  InspectArguments inspect;
  CLI::App* inspect_command = app.add_subcommand("inspect", "show the variable and constraint layout");
  addScenarioOptions(inspect_command, inspect.scenario);
  inspect_command
      ->add_option("--out", inspect.out, "also write layout.json and the sparsity picture here (default: none)")
      ->type_name("DIR");
  inspect_command->add_flag_callback("--no-plots", [&inspect] { inspect.plots = false; }, "skip the picture");

  std::vector<std::string> list_plugins;
  CLI::App* list_command = app.add_subcommand("list", "registered phase types, gait patterns, terrains, solvers");
  list_command->add_option("--plugin", list_plugins, "load a phase-type plugin library")->type_name("PATH");

  std::string plot_solution, plot_out;
  CLI::App* plot_command = app.add_subcommand("plot", "draw the figures of a solution.json");
  plot_command->add_option("solution", plot_solution, "solution.json")
      ->required()
      ->check(CLI::ExistingFile)
      ->type_name("FILE");
  plot_command->add_option("--out", plot_out, "output folder (default: beside the solution)")->type_name("DIR");

  ViewArguments view;
  CLI::App* view_command =
      app.add_subcommand("view", "write the 3D viewer page of solutions, overlaid when several");
  view_command->add_option("solutions", view.solutions, "solution.json files")
      ->required()
      ->check(CLI::ExistingFile)
      ->type_name("FILE ...");
  view_command->add_option("--out", view.out, "the page to write (default: plan.html beside the first solution)")
      ->type_name("FILE");

  SweepArguments sweep;
  CLI::App* sweep_command =
      app.add_subcommand("sweep", "plan every combination of a grid of overrides, on cores or a Dask cluster");
  addScenarioOptions(sweep_command, sweep.scenario);
  sweep_command->add_option("--grid", sweep.grid, "a key and its values, e.g. --grid gait.dt=0.02,0.025")
      ->required()
      ->type_name("KEY=V1,V2,...");
  sweep_command->add_option("--solver", sweep.solver, solverChoice(" or ") + " (default: the scenario's)")
      ->type_name("NAME");
  sweep_command
      ->add_option_function<std::string>(
          "--dask", [&sweep](const std::string& address) { sweep.dask = true, sweep.dask_address = address; },
          "on Dask: the scheduler at ADDRESS, or without one a local cluster of 2 workers")
      ->expected(0, 1)
      ->type_name("ADDRESS");
  sweep_command->add_option("--workers", sweep.workers, "processes, or local Dask workers (default: every core)")
      ->type_name("N");
  sweep_command->add_option("--out", sweep.out, "output folder (default: " + sweep.out + ")")->type_name("DIR");
  sweep_command->add_flag("--quiet", sweep.quiet, "no progress bar");

  std::string help_topic;
  CLI::App* help_command = app.add_subcommand("help", "show this help, or a command's");
  help_command->add_option("command", help_topic, "the command whose options to show")->type_name("COMMAND");

  try {
    app.parse(argc, argv);
    // Checked here, not with CLI11's excludes(), which would clutter the help.
    if (*no_plots && *some_plots) throw CLI::ExcludesError("--plots", "--no-plots");
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other refusal.
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) message = unknownCommand(app, argv[1]);
    else if (app.get_subcommands().empty())
      message = "a command is required: one of " + commandList(app);
    std::cerr << "kleg: " << message << " (kleg --help for usage)\n";
    return kBadInput;
  }

  if (*help_command) {
    if (help_topic.empty()) {
      // app.help() would show the selected command's, that is help's own.
      std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
      return kConverged;
    }
    for (CLI::App* command : commands(app))
      if (command->get_name() == help_topic) {
        std::cout << command->help(app.get_name());
        return kConverged;
      }
    std::cerr << "kleg: help: " << unknownCommand(app, help_topic) << "\n";
    return kBadInput;
  }
  if (*compare_command && compare.solvers.size() > 1 && compare.models.size() > 1) {
    std::cerr << "kleg: compare: --solvers and --models both name several; one of them must name a single one "
                 "(kleg help compare)\n";
    return kBadInput;
  }

  try {
    if (*plan_command) return runPlan(plan);
    if (*compare_command) return runCompare(compare);
    if (*mpc_command) return runMpc(mpc);
    if (*sweep_command) {
      sweep.dask = sweep.dask || sweep_command->count("--dask") > 0;
      return runSweep(sweep);
    }
    if (*check_command) return runCheck(check);
    if (*inspect_command) return runInspect(inspect);
    if (*list_command) return runList(list_plugins);
    if (*view_command) return runView(view);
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
