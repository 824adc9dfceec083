#pragma once
/// A URDF robot as Pinocchio's model: the floating base, each leg's chain of
/// joints down to its foot frame, and the standing configuration. The robot
/// layer's own header: the one that includes Pinocchio, seen by no other
/// layer.

#include <pinocchio/multibody.hpp>

#include <string>
#include <vector>

#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {

/// One leg: the joints from the base down to the foot, each one degree of
/// freedom with position limits.
struct LegChain {
  std::string name;                        ///< robot.legs[i].name
  pinocchio::FrameIndex foot = 0;          ///< the foot frame
  std::vector<pinocchio::JointIndex> joints;  ///< base to foot
  std::vector<int> q_index;                ///< each joint's index in q
  std::vector<int> v_index;                ///< and in v (the same rows of τ)
  double foot_radius = 0.0;                ///< the sphere's radius about the foot frame, else 0 [m]
};

struct PinocchioRobot {
  pinocchio::Model model;                  ///< root joint: a free flyer (q: x y z, qx qy qz qw)
  pinocchio::FrameIndex base = 0;          ///< the floating base's frame
  std::vector<LegChain> legs;              ///< robot.legs order
  Eigen::VectorXd q_stand;                 ///< q_s, base at the identity
  /// The joints after the free flyer, in v order (v index 6 + i): their URDF names.
  std::vector<std::string> joint_names;
};

/// The bytes of a URDF or SRDF robot.urdf or robot.stand.srdf names
/// (package:// resolved), read when the file has at most
/// limits::kRobotFileBytes; else UrdfRobotError at `key`. `path` is set to
/// the file read.
std::string readRobotFile(const std::string& written, const std::string& key, std::string& path);

/// Builds the model from the URDF's text (no meshes are read) and the stand
/// from robot.stand (an SRDF's text when it has srdf). Throws UrdfRobotError
/// naming the scenario key for a malformed file, a foot frame that does not
/// exist, a leg joint that is continuous, floating or without limits, a
/// chain shared by two feet, a stand missing a leg joint or outside its limits.
PinocchioRobot loadPinocchioRobot(const UrdfRobot& robot, const std::string& urdf_text, const std::string& srdf_text);
/// The same, reading the files robot.urdf and robot.stand.srdf name.
PinocchioRobot loadPinocchioRobot(const UrdfRobot& robot);

}  // namespace kleg
