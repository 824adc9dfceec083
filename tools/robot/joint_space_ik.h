#pragma once
/// Whole-body inverse kinematics of a URDF robot with its base free
/// (docs/outputs.md, the plan in joint space): the CoM at a point, the base at an orientation and each contact
/// point at its target, by damped Gauss–Newton (Levenberg–Marquardt) on
/// Pinocchio's Jacobians within the legs' position limits. The robot layer's
/// own header (it includes Pinocchio's).

#include <pinocchio/multibody.hpp>

#include <vector>

#include "kleg/tools/robot/pinocchio_robot.h"

namespace kleg {

struct IkTarget {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();               ///< [m]
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();   ///< the base's, in the world
  std::vector<Eigen::Vector3d> contact;                        ///< [K] each contact point [m]
};

struct IkResult {
  Eigen::VectorXd q;
  double error = 0.0;             ///< the largest of the CoM's and the contact points' errors [m]
  std::vector<double> leg_error;  ///< [K] [m]
  int iterations = 0;
};

struct IkSettings {
  double tolerance = 1e-6;   ///< [m], and [rad] for the orientation
  int max_iterations = 100;
  double damping = 1e-8;     ///< the least Levenberg–Marquardt damping
};

class WholeBodyIk {
 public:
  /// `model` is the robot's (a copy with other gravity will do: only its
  /// kinematics and masses are read).
  WholeBodyIk(const PinocchioRobot& robot, const pinocchio::Model& model, IkSettings settings);

  /// Residual rows: CoM (3), base orientation log₃(R_dᵀ R) (3), then each
  /// contact point (3 per leg); the contact point is the foot frame minus
  /// foot_radius along the world's z.
  int rows() const { return 6 + 3 * static_cast<int>(legs_.size()); }
  /// The columns the IK moves: the base (6) and every leg joint, as v indices.
  const std::vector<int>& columns() const { return columns_; }

  Eigen::VectorXd residual(const Eigen::VectorXd& q, const IkTarget& target);
  /// d residual / d v over columns(), v the tangent at q (pinocchio::integrate).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q, const IkTarget& target);

  /// From `guess`; joint limits hold at every iterate.
  IkResult solve(const Eigen::VectorXd& guess, const IkTarget& target);

  /// q_s with the base turned to `orientation` and moved so that the CoM is
  /// at `com`: the first guess.
  Eigen::VectorXd standAt(const Eigen::Vector3d& com, const Eigen::Matrix3d& orientation);

 private:
  void clampToLimits(Eigen::VectorXd& q) const;
  /// The base's and feet's placements from the joints' (after a kinematics pass).
  void updateTaskFrames();

  const pinocchio::Model& model_;
  pinocchio::Data data_;
  pinocchio::FrameIndex base_;
  std::vector<LegChain> legs_;
  Eigen::VectorXd q_stand_;
  std::vector<int> columns_;
  IkSettings settings_;
};

}  // namespace kleg
