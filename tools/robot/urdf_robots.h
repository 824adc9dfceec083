#pragma once
/// The robot layer's face to the layers above: the derivation of a URDF
/// robot, cached, and its installation as the scenario loader's
/// RobotDerivation. Nothing of Pinocchio's shows here.

#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {

/// Derives the robot (docs/robots.md), reading the cache first and writing
/// it after a derivation; `cached`, when given, says whether it was read.
/// Throws UrdfRobotError.
DerivedRobot deriveUrdfRobot(const UrdfRobot& robot, double friction, bool* cached = nullptr);

/// setRobotDerivation(deriveUrdfRobot): robot.urdf scenarios load from now on.
void installUrdfRobots();

}  // namespace kleg
