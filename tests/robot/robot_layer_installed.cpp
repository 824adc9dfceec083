// Every test of this binary loads robot.urdf scenarios the way kleg's
// front ends do: with the robot layer's derivation installed.
#include "kleg/tools/robot/urdf_robots.h"

namespace {
const bool kInstalled = (kleg::installUrdfRobots(), true);
}  // namespace
