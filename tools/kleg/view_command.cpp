/// `kleg view`: the 3D viewer page of one or more solutions.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "command_options.h"
#include "commands.h"
#include "viewer_page.h"

namespace kleg::cli {

std::string defaultViewPath(const std::string& solution) {
  return (std::filesystem::path(solution).parent_path() / "plan.html").string();
}

int runView(const ViewArguments& arguments) {
  std::vector<ViewedPlan> plans;
  for (const std::string& path : arguments.solutions) plans.push_back(readViewedPlan(path));
  const std::string page = viewerPage(plans);
  const std::string out = arguments.out.empty() ? defaultViewPath(arguments.solutions.front()) : arguments.out;
  // Written beside and renamed over, so that a reader never sees half a page.
  const std::string partial = out + ".kleg-tmp-" + std::to_string(::getpid());
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file << page;
    file.flush();
    if (!file) {
      std::filesystem::remove(partial);
      throw std::runtime_error("cannot write " + out);
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, out, error);
  if (error) {
    std::filesystem::remove(partial);
    throw std::runtime_error("cannot write " + out + ": " + error.message());
  }
  std::printf("wrote %s (%zu plan%s, %.1f MB): open it in a browser\n", out.c_str(), plans.size(),
              plans.size() == 1 ? "" : "s", page.size() / 1e6);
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
  return {command, [view] { return runView(*view); }};
}

}  // namespace kleg::cli
