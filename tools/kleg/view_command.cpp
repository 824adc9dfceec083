/// `kleg view`: the 3D viewer page of one or more solutions.
#include <filesystem>

#include "command_options.h"
#include "commands.h"
#include "kleg/core/input/error.h"
#include "kleg/tools/schema/schema_check.h"
#include "viewed_simulation.h"
#include "viewer_page.h"

namespace kleg::cli {

std::string defaultViewPath(const std::string& solution) {
  return (std::filesystem::path(solution).parent_path() / "plan.html").string();
}

namespace {

/// A solution read for the page, refused unless it matches
/// docs/schema/solution.schema.json: the page draws any plan kleg plan wrote,
/// and only such plans.
ViewedPlan readSolution(const std::string& path) {
  ViewedPlan plan = readViewedPlan(path);
  if (const auto fault = schema::checkAgainstSchema("solution", plan.solution.dump()))
    throw InputError(SourceLocation{path, 0}, fault->key, fault->message);
  return plan;
}

}  // namespace

int runView(const ViewArguments& arguments) {
  const std::string out = arguments.out.empty() ? defaultViewPath(arguments.solutions.front()) : arguments.out;
  std::vector<ViewedPlan> plans;
  std::vector<std::string> inputs = arguments.solutions;
  for (const std::string& path : arguments.solutions) {
    ViewedPlan plan = readSolution(path);
    // --simulation names the first plan's; else each shows the one beside it, if any.
    const bool first = plans.empty();
    const std::optional<std::string> folder =
        first && !arguments.simulation.empty() ? std::optional<std::string>(arguments.simulation) : simulationBeside(path);
    if (folder) {
      plan.simulation = readViewedSimulation(*folder, path, plan.solution);
      for (const char* file : {"simulate.csv", "simulate.json"})
        inputs.push_back((std::filesystem::path(*folder) / file).string());
    }
    plans.push_back(std::move(plan));
  }
  checkNotAnInput(out, inputs);
  writePageFile(out, viewerPage(plans), plans.size());
  return kConverged;
}

Command addViewCommand(CLI::App& kleg) {
  auto view = std::make_shared<ViewArguments>();
  CLI::App* command = kleg.add_subcommand("view", "write the 3D viewer page of solutions, overlaid when several");
  command->add_option("solutions", view->solutions, "solution.json files")
      ->required()
      ->check(CLI::ExistingFile)
      ->type_name("FILE ...");
  command->add_option("--out", view->out, "the page to write (default: plan.html beside the first solution)")
      ->type_name("FILE");
  command->add_option("--simulation", view->simulation,
                      "the kleg simulate folder of the first solution, overlaid (default: simulate beside each "
                      "solution, when there is one)")
      ->type_name("DIR");
  return {command, [view] { return runView(*view); }};
}

}  // namespace kleg::cli
