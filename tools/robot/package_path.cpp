#include "kleg/tools/robot/package_path.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {
namespace {

std::vector<std::string> pathList(const char* variable) {
  std::vector<std::string> folders;
  const char* value = std::getenv(variable);
  if (value == nullptr) return folders;
  std::stringstream stream(value);
  for (std::string folder; std::getline(stream, folder, ':');)
    if (!folder.empty()) folders.push_back(folder);
  return folders;
}

}  // namespace

std::string resolvePackagePath(const std::string& path, const std::string& key) {
  const std::string scheme = "package://";
  if (path.rfind(scheme, 0) != 0) return path;
  const std::string rest = path.substr(scheme.size());
  const std::string name = rest.substr(0, rest.find('/'));
  const std::string inside = rest.size() > name.size() ? rest.substr(name.size() + 1) : "";
  if (name.empty() || inside.empty())
    throw UrdfRobotError(key, "'" + path + "' is not package://NAME/PATH");
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  for (const std::string& folder : pathList("ROS_PACKAGE_PATH")) {
    candidates.push_back(fs::path(folder) / name / inside);
    if (fs::path(folder).filename() == name) candidates.push_back(fs::path(folder) / inside);
  }
  for (const std::string& prefix : pathList("AMENT_PREFIX_PATH"))
    candidates.push_back(fs::path(prefix) / "share" / name / inside);
  candidates.push_back(fs::path(KLEG_ROBOT_PACKAGES) / name / inside);
  std::error_code ignored;
  for (const fs::path& candidate : candidates)
    if (fs::is_regular_file(candidate, ignored)) return candidate.string();
  throw UrdfRobotError(key, "package '" + name + "' has no file " + inside + " in ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or " +
                                KLEG_ROBOT_PACKAGES);
}

}  // namespace kleg
