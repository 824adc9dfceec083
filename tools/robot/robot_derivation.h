#pragma once
/// What the centroidal model needs of a URDF robot (docs/robots.md): mass,
/// CoM, composite inertia, each leg's nominal contact point, reach box and
/// largest normal force, derived with Pinocchio at q_s, base at the identity.

#include <Eigen/Core>

#include "kleg/tools/robot/pinocchio_robot.h"

namespace kleg {

/// Inverse kinematics of one leg's joints alone (the base and every other
/// joint held at q_s): Levenberg–Marquardt on the position rows of
/// Pinocchio's frame Jacobian (LOCAL_WORLD_ALIGNED), each step clamped to
/// the joints' position limits minus the margin, from several seeds.
class LegIk {
 public:
  static constexpr double kTolerance = 1e-9;  ///< [m] residual of a solution
  static constexpr int kIterations = 100;     ///< per seed

  LegIk(const PinocchioRobot& robot, std::size_t leg, double joint_margin);

  /// The contact point (foot frame − foot_radius · e_z) at q [m].
  Eigen::Vector3d contactPoint(const Eigen::VectorXd& q);
  /// q with the leg's joints set so that the contact point is at `target`,
  /// tried from `q` itself first; false when no seed gets within kTolerance.
  bool solve(const Eigen::Vector3d& target, Eigen::VectorXd& q);
  /// The translational Jacobian of the foot's material point at the contact
  /// point, the leg's columns only (3 × joints).
  Eigen::MatrixXd contactJacobian(const Eigen::VectorXd& q);

  const Eigen::VectorXd& lower() const { return lower_; }  ///< leg joints, margin taken off
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  bool descend(const Eigen::Vector3d& target, Eigen::VectorXd& q);

  const PinocchioRobot& robot_;
  const LegChain& leg_;
  pinocchio::Data data_;
  Eigen::VectorXd lower_, upper_;
  // 6 × nv, of the type Pinocchio's library instantiates computeFrameJacobian
  // for: any other compiles the whole algorithm into this layer again.
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian_;
  std::vector<Eigen::VectorXd> seeds_;  // leg joint values
};

/// The 5×5×5 grid of the box centre ± half_widths, corners included.
std::vector<Eigen::Vector3d> reachGrid(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_widths);

/// Derives every value docs/robots.md lists, overrides of `keys` applied,
/// with μ = `friction`. Throws UrdfRobotError for a foot that does not stand
/// below the CoM or a derived reach box that is empty.
DerivedRobot deriveFromModel(const PinocchioRobot& robot, const UrdfRobot& keys, double friction);

}  // namespace kleg
