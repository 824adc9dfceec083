#pragma once
/// The whole-body controller's rigid-body terms of the URDF robot at a
/// measured state: the mass matrix, the nonlinear effects, the CoM's and the
/// feet's positions, velocities, drifts J̇ v and Jacobians. Pinocchio
/// computes them in robot_dynamics.cpp; no other source includes it, so that
/// Pinocchio's heavy templates compile once and beside the QP's
/// (dense_qp.cpp).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kleg::simulate {

struct SimulationPlan;
struct RobotState;

/// The terms at one state; v is Pinocchio's: the free flyer's rows in the
/// base frame, then the joints in the URDF's order (RobotDynamics::jointV).
struct DynamicsTerms {
  Eigen::MatrixXd M;             ///< [nv×nv] the mass matrix, both triangles
  Eigen::VectorXd nle;           ///< [nv] Coriolis, centrifugal and gravity terms h
  Eigen::Vector3d com, com_velocity, com_drift;  ///< drift: the CoM's acceleration at v̇ = 0 [m/s²]
  Eigen::MatrixXd Jcom;          ///< [3×nv]
  Eigen::MatrixXd Jfoot;         ///< [3K×nv] each foot frame's linear rows, world-aligned
  std::vector<Eigen::Vector3d> foot_position, foot_velocity, foot_drift;  ///< [K] world frame
};

class RobotDynamics {
 public:
  /// Reads `urdf_path` (a free-flyer on its root link). Throws InputError
  /// naming the solution's key for a joint or foot frame the URDF lacks.
  RobotDynamics(const SimulationPlan& plan, const std::string& urdf_path);
  ~RobotDynamics();
  RobotDynamics(const RobotDynamics&) = delete;
  RobotDynamics& operator=(const RobotDynamics&) = delete;

  int nv() const;
  /// [nj] each plan joint's index in v (and in the rows of M and h).
  const std::vector<int>& jointV() const;
  /// [K] the plan's foot frames at a configuration: base position and
  /// quaternion x y z w, joints in plan order.
  std::vector<Eigen::Vector3d> feetAt(const std::array<double, 7>& base, const std::vector<double>& joints);
  /// The terms at `state` into `terms` (sized on the first call).
  void evaluate(const RobotState& state, DynamicsTerms& terms);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// log₃: the rotation vector of a rotation matrix, as Pinocchio computes it.
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& rotation);

}  // namespace kleg::simulate
