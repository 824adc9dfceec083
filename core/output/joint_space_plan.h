#pragma once
/// The plan in joint space: a URDF robot's configuration, joint velocities,
/// accelerations and torques at every knot of a solved plan, and what the
/// massless-legs model left out. Plain data: the robot layer (tools/robot)
/// fills it, the writers here print it (docs/outputs.md, the plan in joint
/// space).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace kleg {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector7d = Eigen::Matrix<double, 7, 1>;

struct JointSpacePlan {
  std::vector<std::string> names;  ///< [nj] the URDF's joints after the floating base, in v order
  std::vector<int> leg;            ///< [nj] the leg each joint moves, −1 for other limbs (held at the stand)
  std::vector<std::string> legs;   ///< [K] leg names
  std::vector<bool> prismatic;     ///< [nj] a sliding joint: m, N instead of rad, N m
  /// Per joint limits; NaN where the URDF gives none (a continuous joint has
  /// no position limits, an effort of 0 is no limit).
  Eigen::VectorXd lower, upper;    ///< [rad] or [m]
  Eigen::VectorXd velocity;        ///< [rad/s] or [m/s]
  Eigen::VectorXd effort;          ///< [N m] or [N]
  std::vector<double> time;        ///< [N+1] t_i [s]
  std::vector<Eigen::VectorXd> q;     ///< [N+1][nj] joint positions
  std::vector<Eigen::VectorXd> dq;    ///< [N+1][nj] v_i = (q_{i+1} ⊖ q_i) / h_i, joint rows
  std::vector<Eigen::VectorXd> ddq;   ///< [N+1][nj] a_i = (v_{i+1} − v_i) / h_i, joint rows
  std::vector<Eigen::VectorXd> tau;   ///< [N][nj] τ_i with the forces of interval i
  std::vector<Vector7d> base;         ///< [N+1] base position [m] and quaternion x y z w
  /// [N+1] the largest IK error at the knot over the CoM and every contact
  /// point [m] (the orientation's is 0 up to round-off: the base turns freely).
  std::vector<double> ik_residual;
  std::vector<std::vector<double>> ik_leg_residual;  ///< [N+1][K] each contact point's error [m]
  /// [N] the base rows of RNEA − Σ Jᵀ F − J_comᵀ F_e: force [N] and moment
  /// about the CoM [N m], both in the world frame.
  std::vector<Vector6d> base_wrench_residual;
  std::vector<double> momentum_mismatch;  ///< [N+1] ‖A_G(q_i) v_i − (l_i, k_i)‖ [kg m/s, kg m²/s]
  double ik_tolerance = 1e-6;              ///< [m] what the IK was asked to reach
};

/// One joint quantity against its limit, at its worst over the plan.
struct JointLimitCheck {
  int joint = -1;        ///< index in names; −1 when no joint has this limit
  int knot = -1;         ///< the knot (for torque: the interval) where it is worst
  double value = 0.0;    ///< the joint's value there
  double limit = 0.0;    ///< the bound it is measured against (the nearer one, for position)
  double usage = 0.0;    ///< |value| / limit; for position, how far past the bound (> 0 outside) [rad or m]
  bool exceeded = false;
};

struct JointSpaceChecks {
  JointLimitCheck position, velocity, torque;
  double ik_residual = 0.0;  ///< [m]
  int ik_knot = 0;
  int ik_leg = -1;           ///< −1: the CoM
  double base_force = 0.0;   ///< max ‖force part‖ of the base wrench residual [N]
  double base_moment = 0.0;  ///< max ‖moment part‖ [N m]
  double momentum_mismatch = 0.0;
  int momentum_knot = 0;
};

/// The worst value of each check over every knot and joint.
JointSpaceChecks checkJointSpace(const JointSpacePlan& plan);

/// One line per exceeded limit and for an IK that fell short, e.g.
/// "FR_calf_joint (leg FR) torque 31.2 N m > effort 23.7 N m at t = 1.320 s".
std::vector<std::string> jointSpaceWarnings(const JointSpacePlan& plan, const JointSpaceChecks& checks);

/// The summary's lines: every check with its worst value, then the warnings.
std::string jointSpaceSummary(const JointSpacePlan& plan, const JointSpaceChecks& checks);

}  // namespace kleg
