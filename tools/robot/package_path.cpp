#include "kleg/tools/robot/package_path.h"

#include "kleg/core/input/package_uri.h"
#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {

std::string resolvePackagePath(const std::string& path, const std::string& key) {
  if (!isPackageUri(path)) return path;
  std::string problem;
  const std::string file = resolvePackageUri(path, KLEG_ROBOT_PACKAGES, problem);
  if (file.empty()) throw UrdfRobotError(key, "'" + path + "': " + problem);
  return file;
}

}  // namespace kleg
