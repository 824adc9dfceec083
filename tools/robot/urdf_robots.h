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

/// How a leg reaches the 5×5×5 grid of a box about its contact point at
/// the stand: by its IK (robot_derivation.h), each solution checked by
/// Pinocchio's forward kinematics.
struct ReachCheck {
  bool reached = false;        ///< the IK reached every grid point
  double worst_residual = 0.0; ///< max |FK contact point − target| over the solutions [m]
  bool within_limits = false;  ///< every solution within the limits minus joint_margin
};
ReachCheck checkReach(const UrdfRobot& robot, std::size_t leg, const Eigen::Vector3d& half_widths);

/// setRobotDerivation(deriveUrdfRobot): robot.urdf scenarios load from now on.
void installUrdfRobots();

}  // namespace kleg
