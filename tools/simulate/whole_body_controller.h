#pragma once
/// The whole-body inverse-dynamics controller (docs/simulate.md): at every
/// step one QP over the generalized accelerations v̇ and the stance feet's
/// contact forces f, subject to the floating base's rows of the dynamics,
/// stance feet that do not accelerate, the friction pyramid, the normal
/// force bounds and the effort limits; its cost tracks the plan's CoM, base
/// orientation, swing feet, posture and forces. The joint torques follow
/// from the actuated rows, τ = M_a v̇ + h_a − J_caᵀ f. Rigid-body dynamics
/// are Pinocchio's (robot_dynamics.h), the QP is ProxQP's (dense_qp.h);
/// neither appears in this header.

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace kleg::simulate {

struct SimulationPlan;
struct SimulateOptions;

/// The measured state, as MuJoCo's free joint and the plan's joints hold it.
struct RobotState {
  std::array<double, 7> base{};     ///< position [m], quaternion x y z w
  std::array<double, 3> linear{};   ///< [m/s] the base origin's velocity, world frame
  std::array<double, 3> angular{};  ///< [rad/s] the base's angular velocity, base frame
  std::vector<double> q, dq;        ///< [nj] plan joint order
};

/// One task's feedback: Kp = ω², Kd = 2 ζ ω with ω = 2π · frequency.
struct TaskGains {
  double frequency = 0.0;  ///< [Hz]
  double damping_ratio = 1.0;
  double kp() const;
  double kd() const;
};

/// The controller's settings (SimulateOptions holds the defaults).
struct WholeBodyGains {
  TaskGains com, orientation, swing, posture;
  double com_weight = 0.0, orientation_weight = 0.0, swing_weight = 0.0, posture_weight = 0.0;
  double force_weight = 0.0;           ///< [1/N²] on f − f_plan
  double regularisation = 0.0;         ///< on every decision variable
  double contact_time_constant = 0.0;  ///< [s] a stance foot's measured velocity is brought to rest in it
};

/// The friction pyramid's coefficient for a ground of friction μ: μ/√2,
/// whose pyramid lies inside MuJoCo's elliptic cone.
double pyramidFriction(double mu);

/// What one control step did.
struct WholeBodyStep {
  bool solved = false;  ///< false: the QP found no solution, τ is left to the caller's fallback
  double solve_seconds = 0.0;  ///< [s] building and solving the QP, dynamics included
};

class WholeBodyController {
 public:
  /// Reads `urdf_path` with Pinocchio (a free-flyer on its root link) and
  /// the plan's references at its knots. Throws InputError naming the
  /// solution's key for a joint or foot frame the URDF lacks.
  WholeBodyController(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options);
  ~WholeBodyController();
  WholeBodyController(const WholeBodyController&) = delete;
  WholeBodyController& operator=(const WholeBodyController&) = delete;

  /// Tracks `plan` from now on: a plan of the same robot (its joints and
  /// legs), which must outlive the calls of control that follow.
  void follow(const SimulationPlan& plan);

  /// The joint torques [nj] at fraction `a` of interval i with the plan's
  /// contact set of that interval, unclipped (the QP bounds them by the
  /// effort limits).
  WholeBodyStep control(const RobotState& state, int interval, double a, std::vector<double>& tau);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kleg::simulate
