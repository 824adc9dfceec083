#pragma once
/// Robots and plans for the joint-space tests: the Go2 of example-robot-data
/// standing, and a box-bodied quadruped with nearly massless legs.

#include <pinocchio/multibody.hpp>

#include <optional>
#include <string>

#include "kleg/core/output/plan.h"
#include "kleg/tools/robot/joint_space_pass.h"
#include "kleg/tools/robot/pinocchio_robot.h"

namespace kleg::test {

/// Go2 with its SRDF stand; legs FL, FR, RL, RR on their foot links.
PinocchioRobot go2();

/// A 10 kg box (0.6 × 0.3 × 0.1 m) with four three-joint legs (hip roll,
/// thigh and knee pitch, 0.2 m links) that together weigh 0.1 % of it,
/// written as a URDF into the test's temporary folder; robot.legs[i].foot_radius
/// `foot_radius` when given.
PinocchioRobot lightLeggedBox(std::optional<double> foot_radius = std::nullopt);

/// The contact points and CoM at the stand, base at the identity.
struct Stand {
  Eigen::Vector3d com;
  std::vector<Eigen::Vector3d> contact;
  double mass = 0.0;
};
Stand standOf(const PinocchioRobot& robot);

/// N intervals of h, all legs on their stand contact points, the CoM still
/// on the stand CoM, each leg carrying m g0 / K, zero momenta.
Plan standingPlan(const PinocchioRobot& robot, int N, double h, double g0);

/// The options of a level plan heading along x.
JointSpaceOptions levelOptions(const Plan& plan, double g0);

/// q of knot i as Pinocchio's configuration (every joint one degree of freedom).
Eigen::VectorXd configuration(const JointSpacePlan& joints, std::size_t knot);

}  // namespace kleg::test
