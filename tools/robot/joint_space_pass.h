#pragma once
/// The plan in joint space (docs/outputs.md): after the solve, each knot's
/// whole-body configuration by inverse kinematics, velocities and
/// accelerations by the discrete model's differences, and the torques of
/// inverse dynamics under the planned contact forces. No Pinocchio header is
/// needed to call it.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "kleg/core/output/joint_space_plan.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {

struct PinocchioRobot;

/// What the pass needs beyond the robot and the plan.
struct JointSpaceOptions {
  /// The base's heading at each knot when the plan has no orientation
  /// (centroidal, point_mass): the reference yaw ψ(t_i) [rad], base level.
  /// A rigid_body plan's θ_i is used instead.
  std::vector<double> heading;
  bool final_rest = true;                           ///< task.final.rest: v_N = 0, else v_N = v_{N−1}
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};         ///< [m/s²]
  double ik_tolerance = 1e-6;                       ///< [m] (and rad for the base orientation)
  int ik_max_iterations = 100;                      ///< per knot
  double ik_damping = 1e-8;                         ///< Levenberg–Marquardt's least damping

  /// Throws std::invalid_argument naming the option.
  void validate() const;
};

/// What a solved problem gives the pass: the reference heading, whether the
/// plan ends at rest (task.final.rest, where the plan reaches T) and gravity.
JointSpaceOptions jointSpaceOptions(const PlanningProblem& problem);

/// The pass over every knot of `plan`. Throws std::invalid_argument when the
/// plan's legs are not the robot's or `heading` does not cover its knots.
JointSpacePlan planInJointSpace(const PinocchioRobot& robot, const Plan& plan, const JointSpaceOptions& options);
/// The same for the robot of robot.urdf, read here (loadPinocchioRobot: it
/// throws UrdfRobotError for a file that cannot be read).
JointSpacePlan planInJointSpace(const UrdfRobot& robot, const Plan& plan, const JointSpaceOptions& options);

/// The pass for one robot, its URDF read once: what a loop that passes a
/// plan every tick calls.
class JointSpacePass {
 public:
  /// Throws UrdfRobotError as loadPinocchioRobot does.
  explicit JointSpacePass(const UrdfRobot& robot);
  ~JointSpacePass();
  JointSpacePass(const JointSpacePass&) = delete;
  JointSpacePass& operator=(const JointSpacePass&) = delete;

  JointSpacePlan operator()(const Plan& plan, const JointSpaceOptions& options) const;

 private:
  std::unique_ptr<const PinocchioRobot> robot_;
};

}  // namespace kleg
