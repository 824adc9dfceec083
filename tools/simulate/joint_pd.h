#pragma once
/// The baseline controller: joint PD toward the plan's q(t), dq(t) with the
/// plan's torques τ(t) (joints.tau, docs/outputs.md) as feed-forward,
/// clipped at the URDF's effort limits. It has no feedback on the floating
/// base.

#include <vector>

namespace kleg::simulate {

struct SimulationPlan;
struct SimulateOptions;

/// One gain pair for every joint, from the robot: a joint that moves a foot
/// at the lever h (robot.nominal_height: the CoM above the feet) carries the body share
/// m/K of a leg; with the natural frequency ω = 2π f and damping ratio ζ of
/// SimulateOptions, kp = ω² (m/K) h² and kd = 2 ζ ω (m/K) h².
struct JointPdGains {
  double inertia = 0.0;  ///< (m/K) h² [kg m²]
  double kp = 0.0;       ///< [N m/rad]
  double kd = 0.0;       ///< [N m s/rad]
};

JointPdGains jointPdGains(const SimulationPlan& plan, const SimulateOptions& options);

/// The torque of one joint, τ_ff + kp (q_ref − q) + kd (v_ref − v), clipped
/// at ±effort (no limit when effort ≤ 0); `saturated` says it was.
double jointTorque(const JointPdGains& gains, double tau_ff, double q_ref, double v_ref, double q, double v,
                   double effort, bool& saturated);

}  // namespace kleg::simulate
