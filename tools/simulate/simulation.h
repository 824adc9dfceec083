#pragma once
/// A plan run on the simulated robot (docs/simulate.md): settled on the
/// ground holding q_0, then tracked by the whole-body controller or the
/// joint PD baseline at every step, with what MuJoCo measures recorded at
/// the plan's knots and summarised over every step.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/scenario/scenario.h"
#include "kleg/tools/simulate/joint_pd.h"

namespace kleg::simulate {

struct SimulationPlan;
struct SimulateOptions;

/// The simulated robot at one instant: a row of simulate.csv.
struct SimulationSample {
  double time = 0.0;                  ///< [s] from the plan's start; negative while settling
  std::array<double, 7> base{};       ///< position [m], quaternion x y z w
  std::array<double, 3> com{};        ///< [m] MuJoCo's whole-body CoM
  std::array<double, 3> planned_com{};  ///< [m] the plan's, interpolated; the first knot's while settling
  std::vector<double> q;              ///< [nj] [rad]
  std::vector<std::array<double, 3>> force;  ///< [K] the ground's force on each foot, world frame [N]
  std::vector<double> slip;           ///< [K] horizontal travel of the foot since it touched down in this stance [m]
};

/// One stance of the plan on one leg, as simulated.
struct StanceSlip {
  int leg = 0;
  double start = 0.0, end = 0.0;  ///< [s] the plan's stance
  double slip = 0.0;              ///< [m] the largest horizontal travel of the foot after it touched down
  bool touched = false;           ///< MuJoCo saw the foot on the ground during the stance
};

struct SimulationSummary {
  double com_error_max = 0.0;          ///< [m] ‖c − c_plan‖ over every step of the plan
  double com_error_final = 0.0;        ///< [m] at the plan's end (or the fall)
  double orientation_error_max = 0.0;  ///< [rad] the base's rotation from the plan's
  std::vector<double> slip_max;        ///< [K] [m] over the leg's stances
  std::vector<StanceSlip> stances;
  long slipped_stances = 0;            ///< stances whose slip exceeds SimulateOptions::slip_limit
  bool fell = false;
  double fall_time = 0.0;              ///< [s] when it fell
  std::string fall_reason;             ///< "base 0.12 m above the ground, below 0.16 m" or "FL_calf touches the ground"
  long saturations = 0;                ///< joint torques clipped at the effort limit, summed over every step (settle too) and joint
  long steps = 0;                      ///< simulation steps run, the settle included
  double settle_seconds = 0.0;         ///< [s]
  static constexpr double kSupportWindow = 0.1;  ///< [s] the end of the settle support_ratio averages over
  /// Σ of the feet's vertical forces over m |g|, averaged over the settle's last kSupportWindow.
  double settle_support_ratio = 0.0;
  double settle_base_height_min = 0.0; ///< [m] the lowest the base came while settling
  double simulated_seconds = 0.0;      ///< [s] settle and plan
  double wall_seconds = 0.0;           ///< [s] spent stepping
  double real_time_factor = 0.0;       ///< simulated over wall seconds
  long contact_mismatches = 0;         ///< steps × legs of the plan where MuJoCo's contact is not the plan's
};

/// The whole-body controller's QP over the plan's steps (empty under joint PD).
struct QpSummary {
  long solves = 0;                 ///< control steps that built and solved the QP
  long failures = 0;               ///< of them, with no solution: joint PD ran that step instead
  double median_seconds = 0.0;     ///< [s] per step, dynamics, QP and torques
  double max_seconds = 0.0;        ///< [s] the worst step
};

struct SimulationRun {
  JointPdGains gains;
  std::vector<SimulationSample> samples;  ///< at the plan's knots, and at the same spacing while settling
  SimulationSummary summary;
  QpSummary qp;
  std::string mujoco_version;
  std::vector<double> foot_radius;          ///< [K] [m] the spheres simulated
  std::vector<std::string> dropped_meshes;  ///< collision meshes MuJoCo could not read
  int collision_geoms = 0;                  ///< the URDF's collision geometry kept for falls
  int shank_geoms = 0;                      ///< geometry of the links the feet are fixed to, touching nothing
  std::array<double, 2> solref{};           ///< the floor's contact solref, as compiled (MuJoCo's default)
  std::array<double, 5> solimp{};           ///< and solimp
  double fall_height_fraction = 0.0;        ///< a base below this fraction of its planned height fell
  double slip_limit = 0.0;                  ///< [m] a stance whose foot travelled farther slipped
};

/// The whole robot's centroidal state, as the simulator measures it.
struct CentroidalState {
  std::array<double, 3> com{};      ///< [m]
  std::array<double, 3> lin_mom{};  ///< [kg m/s] m ċ
  std::array<double, 3> ang_mom{};  ///< [kg m²/s] about the CoM, world frame
  std::array<double, 7> base{};     ///< the base's position [m] and quaternion x y z w
};

/// A simulation driven interval by interval, each by the plan it is given:
/// the robot set down and settled at the first plan's first knot (begin),
/// then any plan of the same robot followed, one interval at a time, from
/// where the robot stands (a receding-horizon loop gives each tick's window).
class Simulator {
 public:
  /// Builds the robot from `urdf_path` (MujocoRobot) and, for the
  /// whole-body controller, its dynamics. Throws InputError for a URDF
  /// MuJoCo or Pinocchio cannot use. `plan` and `options` must outlive it.
  Simulator(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Sets the robot down at the first plan's first knot and settles it.
  void begin();
  /// Follows interval `interval` of `plan` (which must outlive the next
  /// call), its knot `interval` taken as now, with `forces` [N] on the base
  /// over their own time windows (absolute time, from the plan's start).
  /// Nothing once the robot has fallen.
  void track(const SimulationPlan& plan, int interval, const std::vector<ExternalPush>& forces);
  /// The summary: the last sample, the stances closed, the speed.
  SimulationRun finish();

  bool fell() const;
  const std::string& fallReason() const;  ///< "" while it stands
  CentroidalState centroidal() const;
  /// [m] leg k's contact point: the lowest point of its foot sphere.
  std::array<double, 3> contactPoint(int leg) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Builds the robot from `urdf_path` and runs `plan`. Throws InputError for
/// a URDF MuJoCo cannot use (MujocoRobot).
SimulationRun simulatePlan(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options);

}  // namespace kleg::simulate
