#include "kleg/core/input/package_uri.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

namespace kleg {
namespace {

constexpr const char* kScheme = "package://";

/// The folders of a colon-separated search path in the environment.
std::vector<std::string> searchPath(const char* variable) {
  std::vector<std::string> folders;
  const char* value = std::getenv(variable);
  if (value == nullptr) return folders;
  std::stringstream in(value);
  for (std::string folder; std::getline(in, folder, ':');)
    if (!folder.empty()) folders.push_back(folder);
  return folders;
}

}  // namespace

bool isPackageUri(const std::string& path) { return path.rfind(kScheme, 0) == 0; }

std::string resolvePackageUri(const std::string& uri, const std::string& default_share, std::string& problem) {
  namespace fs = std::filesystem;
  const std::string rest = isPackageUri(uri) ? uri.substr(std::string(kScheme).size()) : "";
  const std::string name = rest.substr(0, rest.find('/'));
  const std::string inside = rest.size() > name.size() ? rest.substr(name.size() + 1) : "";
  if (name.empty() || inside.empty()) {
    problem = "not package://NAME/PATH";
    return "";
  }
  std::vector<fs::path> candidates;
  for (const std::string& folder : searchPath("ROS_PACKAGE_PATH")) {
    candidates.push_back(fs::path(folder) / name / inside);
    if (fs::path(folder).filename() == name) candidates.push_back(fs::path(folder) / inside);
  }
  for (const std::string& prefix : searchPath("AMENT_PREFIX_PATH"))
    candidates.push_back(fs::path(prefix) / "share" / name / inside);
  if (!default_share.empty()) candidates.push_back(fs::path(default_share) / name / inside);
  std::error_code ignored;
  for (const fs::path& candidate : candidates)
    if (fs::is_regular_file(candidate, ignored)) return candidate.string();
  problem = "package '" + name + "' has no file " + inside + " in ROS_PACKAGE_PATH, AMENT_PREFIX_PATH" +
            (default_share.empty() ? std::string() : " or " + default_share);
  return "";
}

}  // namespace kleg
