/// `kleg view`: the 3D viewer page of one or more solutions.
#include <filesystem>

#include "commands.h"
#include "viewer_page.h"

namespace kleg::cli {

std::string defaultViewPath(const std::string& solution) {
  return (std::filesystem::path(solution).parent_path() / "plan.html").string();
}

int runView(const ViewArguments& arguments) {
  const std::string out = arguments.out.empty() ? defaultViewPath(arguments.solutions.front()) : arguments.out;
  checkNotAnInput(out, arguments.solutions);
  std::vector<ViewedPlan> plans;
  for (const std::string& path : arguments.solutions) plans.push_back(readViewedPlan(path));
  writePageFile(out, viewerPage(plans), plans.size());
  return kConverged;
}

}  // namespace kleg::cli
