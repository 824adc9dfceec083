#include "kleg/tools/robot/urdf_robots.h"

#include "kleg/tools/robot/derivation_cache.h"
#include "kleg/tools/robot/pinocchio_robot.h"
#include "kleg/tools/robot/robot_derivation.h"

namespace kleg {

DerivedRobot deriveUrdfRobot(const UrdfRobot& robot, double friction, bool* cached) {
  std::string urdf_path, srdf_path;
  const std::string urdf = readRobotFile(robot.urdf, "robot.urdf", urdf_path);
  const std::string srdf = robot.srdf.empty() ? "" : readRobotFile(robot.srdf, "robot.stand.srdf", srdf_path);
  const std::string key = derivationKey(robot, urdf, srdf, friction);
  std::optional<DerivedRobot> derived = readCachedDerivation(key);
  if (cached) *cached = derived.has_value();
  if (!derived) {
    derived = deriveFromModel(loadPinocchioRobot(robot, urdf, srdf), robot, friction);
    derived->urdf_sha256 = sha256Hex(urdf);
    writeCachedDerivation(key, *derived);
  }
  derived->urdf_path = urdf_path;  // the same bytes may lie elsewhere
  return *derived;
}

void installUrdfRobots() {
  setRobotDerivation([](const UrdfRobot& robot, double friction) { return deriveUrdfRobot(robot, friction); });
}

}  // namespace kleg
