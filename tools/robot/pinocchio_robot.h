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

/// A fault in a URDF robot: the scenario key it belongs to ("robot.legs[2].frame")
/// and, when it lies in the URDF, the element (`joint 'FR_knee'`), so that
/// the loader can name file, line, key and element.
class UrdfRobotError : public std::runtime_error {
 public:
  UrdfRobotError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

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

/// Reads the URDF (no meshes) and the stand. Throws UrdfRobotError naming the
/// scenario key for a missing or malformed file, a foot frame that does not
/// exist, a leg joint that is continuous, floating or without limits, a chain
/// shared by two feet, a stand missing a leg joint.
PinocchioRobot loadPinocchioRobot(const UrdfRobot& robot);

}  // namespace kleg
