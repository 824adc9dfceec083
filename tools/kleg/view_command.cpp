/// `kleg view`: the 3D viewer page of one or more solutions.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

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
  const std::string page = viewerPage(plans);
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

}  // namespace kleg::cli
