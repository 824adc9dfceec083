#pragma once
/// A scenario as docs/scenario.md describes it: robot, environment, task, gait,
/// weights, planner and solver settings, validated and with defaults filled.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/no_go_region.h"
#include "kleg/core/scenario/robot.h"
#include "kleg/core/scenario/urdf_robot.h"
#include "kleg/core/solve/solver_options.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

class Phase;

/// A force at the CoM over a time window (the whole horizon by default).
struct ExternalPush {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< [N]
  double start = 0.0;                               ///< [s]
  double duration = kInfinity;                      ///< [s]

  /// Whether it acts at time t [s]; an interval feels it at its midpoint.
  bool actsAt(double t) const { return t >= start && t < start + duration; }
};

struct Environment {
  double gravity = 9.81;  ///< g0 [m/s²]; the gravity vector is (0, 0, −g0)
  double friction = 0.7;  ///< μ
  std::shared_ptr<const Terrain> terrain;
  std::vector<ExternalPush> external_forces;
  std::vector<NoGoRegion> no_go;

  Eigen::Vector3d gravityVector() const { return {0.0, 0.0, -gravity}; }
};

/// The state a plan starts from instead of rest (task.start_state); each part
/// not given keeps its rest value.
struct StartState {
  std::optional<Eigen::Vector3d> com;          ///< c_0 [m]
  std::optional<Eigen::Vector3d> lin_mom;      ///< l_0 [kg m/s]
  std::optional<Eigen::Vector3d> ang_mom;      ///< k_0 [kg m²/s]
  std::optional<Eigen::Vector3d> orientation;  ///< θ_0 = (roll, pitch, yaw) [rad] (rigid_body)
};

/// What `kleg mpc` does to the robot that the planner is not told of.
struct Simulation {
  std::vector<ExternalPush> pushes;  ///< simulation.pushes, the external_force format
};

struct Task {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();   ///< [m]
  double yaw = 0.0;                                  ///< ψ_goal, the heading at the end [rad]
  double start_yaw = 0.0;                            ///< ψ_start, the heading at the start [rad]; yaw unless given
  bool final_com_xy = true;
  bool final_rest = true;
  StartState start_state;
  /// t_0: the plan covers [t_0, T] of the gait, a whole number of intervals in [s].
  double start_time = 0.0;
  /// Footholds of legs in contact at t_0, by leg index [m]; on the terrain.
  std::map<int, Eigen::Vector3d> stance_feet;
  /// Where the plan ends [s]: T unless a receding window stops short of it
  /// (not a scenario key; the replanning loop sets it). The final conditions
  /// hold only at T.
  double end_time = kInfinity;
  /// Whether the reach rows of the feet of stance_feet take an L1 slack over
  /// the contact run they start (not a scenario key; the replanning loop
  /// sets it for its windows: core/problem/elastic_start.h).
  bool elastic_start = false;
};

/// The range a phase's duration may take when the durations are optimized [s].
struct DurationBounds {
  double min = 0.0;
  double max = 0.0;
};

struct Gait {
  double dt = 0.0;  ///< [s]
  std::vector<std::shared_ptr<const Phase>> phases;
  /// gait.optimize_durations: the bounds of each phase's duration, in the
  /// order of `phases`; empty while every phase lasts what is written.
  std::vector<DurationBounds> duration_bounds;
  /// The plugin that defined each phase type the gait uses from one, by
  /// type, so that what a plugin's phase throws can name it.
  std::map<std::string, std::string> type_plugins;

  double duration() const;
  int intervalCount() const;  ///< N = T/Δt
  bool optimizesDurations() const { return !duration_bounds.empty(); }
};

struct Weights {
  double k = 1.0;
  double F = 1e-4;
  double S = 10.0;
  double theta = 10.0;  ///< w_θ, orientation tracking (rigid_body)
  double swing = 1e-5;  ///< w_P, smoothness of optimized swings [per (m/s²)²]
};

/// The terrain pass and the limits of the ground it accepts.
struct PlannerSettings {
  bool enabled = false;
  std::string planner = "RRTConnect";
  double time_limit = 1.0;  ///< [s]
  unsigned seed = 1;
  /// Steepest mean ground the body may cross: the gradient of the plane
  /// fitted to the ground under the legs' reach box [m/m].
  double max_body_slope = 0.4;
  /// Steepest ground a foot may stand on, |∇h| [m/m] (0.5 ≈ 27°). Steeper
  /// ground than μ allows is refused too: a foot on a slope s needs μ ≥ s.
  double max_foothold_slope = 0.5;
  /// Share of the vertical reach all legs have in common (2·min_λ b_λ^z)
  /// that height differences under the feet may take; the rest is left for
  /// the CoM to move. In (0, 1].
  double step_reach_share = 0.9;
  /// Least distance from the legs' reach box to any no-go region [m]; at the
  /// start and the goal, from the trunk (the CoM and the nominal feet).
  double body_clearance = 0.05;
  /// Least distance from the centre of a foothold cell to any no-go region
  /// [m]; at least half a cell's diagonal, so no point of the cell is in one.
  double foot_clearance = 0.03;
  /// How far the planning area extends beyond start, goal and the no-go
  /// regions [m].
  double area_margin = 0.5;
  /// How far the planning area extends at most beyond start and goal on any
  /// side [m]: the widest detour a path may make.
  double max_detour = 2.0;
  /// Most ground cells (2.5 cm squares) the pass classifies, its fixed cost:
  /// 2.5e5 hold about 65 m of open walk.
  double max_ground_cells = 2.5e5;
  /// On a stones terrain: how far inside its stone's edge every foothold
  /// stays [m]; at least half the edge's smoothing band (the top is flat
  /// there), less than every stone's inscribed radius.
  double stone_margin = 0.02;

  /// Empty when the settings can be used; else the first bad field and why,
  /// as "max_body_slope: must be positive".
  std::string validate() const;
};

/// Which dynamics the plan obeys (docs/model.md): the centroidal model of
/// the base formulation, its point-mass relaxation without angular momentum,
/// or the centroidal model with the base orientation as a variable.
enum class Model { centroidal, point_mass, rigid_body };

/// "centroidal", "point_mass" or "rigid_body": the scenario's spelling.
const char* modelName(Model model);
/// The variables of one knot's state: c, l (point_mass); c, l, k
/// (centroidal); c, l, k, θ (rigid_body).
int knotStateSize(Model model);

struct Scenario {
  std::string name;
  Model model = Model::centroidal;
  std::string file;
  Robot robot;
  /// robot.urdf's keys and what was derived from the file; null for a robot
  /// written by hand. The plan in joint space reads both after the solve.
  std::shared_ptr<const UrdfRobot> urdf_robot;
  std::shared_ptr<const DerivedRobot> derived_robot;
  Environment environment;
  Task task;
  Gait gait;
  Weights weights;
  PlannerSettings planner;
  SolverOptions solver;
  Simulation simulation;
  std::vector<std::string> plugins;  ///< phase-type libraries, as given
  std::shared_ptr<const ConfigNode> source;  ///< the file it came from, for errors found later

  /// Where a dotted key of the scenario was written (file and line).
  SourceLocation where(const std::string& dotted_key) const;

  /// c_start = (start, h(start) + nominal_height).
  Eigen::Vector3d startCom() const;
  /// The goal at the height of the start CoM (the reference keeps z constant).
  Eigen::Vector3d goalCom() const;
};

/// Validates every section but the gait and fills the defaults; the gait's
/// phases are built from `gait` by the layer that owns the phase registry
/// (phases/scenario_loader.h). Throws InputError on any bad input, also for a
/// gap or no-go region with the terrain pass off: nothing else keeps them.
Scenario parseScenario(const ConfigNode& root);
/// Once the gait is built: every push of environment.external_force acts on
/// at least one interval's midpoint, and every push of simulation.pushes on
/// some part of [t_0, T], else an InputError names its start (at or after
/// the end) or duration.
void checkPushesAct(const Scenario& scenario);
/// Once the gait is built: task.start_time is a whole number of intervals
/// before T, and every stance foot belongs to a leg in contact at t_0 and
/// lies on the terrain; else an InputError names the key.
void checkMovingStart(const Scenario& scenario);
/// Applies "key=value" items (--set) in order; InputError names the item.
void applyOverrides(ConfigNode& root, const std::vector<std::string>& overrides);
/// Reads the file and applies "key=value" overrides.
ConfigNode readScenarioFile(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace kleg
