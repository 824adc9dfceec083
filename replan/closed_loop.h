#pragma once
/// The closed loop of `kleg mpc`: a plant (plant.h) driven by a replanner
/// (replanner.h) tick by tick, disturbed by pushes the planner is not told
/// of, beside the open-loop replay of the first plan under the same pushes.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/output/plan.h"
#include "kleg/core/solve/solver_status.h"
#include "kleg/replan/plant.h"
#include "kleg/replan/replanner.h"
#include "kleg/replan/robot_plant.h"

namespace kleg {

/// Which of the loop's two plants a factory makes.
enum class PlantRole { kClosedLoop, kOpenLoop };
/// Makes a plant: the loop makes one for the open-loop replay, then one for itself.
using PlantFactory = std::function<std::shared_ptr<RobotPlant>(PlantRole)>;

struct ClosedLoopSettings {
  ReplanSettings replan;
  int tick_intervals = 1;      ///< Δt_mpc / Δt: the plan's intervals per tick, 1 to the plan's intervals
  double deadline = 0.0;       ///< wall seconds a tick's setup and solve may take; 0: Δt_mpc
  double plant_step = 1e-3;    ///< the RK4 step [s]
  PlantFactory plant;          ///< empty: the centroidal plant (CentroidalPlant, RK4 at plant_step)
};

/// One tick: what was solved, what the plant was given and where it was.
struct TickRecord {
  double time = 0.0;            ///< t_k [s]
  double solve_seconds = 0.0;
  double setup_seconds = 0.0;
  double cpu_seconds = 0.0;     ///< the setup's and the solve's, of the loop's thread
  int iterations = 0;
  SolverStatus status = SolverStatus::kError;
  bool warm = false;
  bool assembled = false;        ///< the window's problem was assembled, not updated
  bool missed_deadline = false;  ///< setup + solve took longer than the deadline
  bool held = false;             ///< the solve failed (not at the iteration cap): the last good plan's input was applied
  StartSlack start_slack;        ///< the slack its held feet's reach rows took (WindowSolve::start_slack)
  BodyState state;               ///< the plant at t_k
  Eigen::Vector3d planned_com = Eigen::Vector3d::Zero();  ///< the first plan's c at t_k
  /// Held over [t_k, t_k+1); input.external is the mean force at the CoM
  /// over the tick, the push included (the plant applies each force over
  /// its own time window).
  PlantInput input;
  Eigen::Vector3d push = Eigen::Vector3d::Zero();          ///< the unknown part of input.external
  /// robot.swing: optimized: the window's swing feet against their boxes and
  /// the ground, as summary.txt checks a plan's (no knots otherwise).
  SwingCheck swing;
};

struct ClosedLoopRun {
  SolverResult first_plan;             ///< the whole plan from the start, solved cold
  std::shared_ptr<const PlanningProblem> first_problem;
  std::vector<TickRecord> ticks;
  BodyState final_state;               ///< the plant at T
  std::vector<BodyState> open_loop;    ///< the first plan replayed under the pushes, at every tick and T
  double tick_seconds = 0.0;           ///< Δt_mpc
  /// Why the plant could carry on no longer, "" when it ran to T; the loop
  /// stops there (ticks ends at the tick it fell in).
  std::string fall;
  double fall_time = 0.0;              ///< [s] the end of the tick it fell in
  std::string open_loop_fall;          ///< the same for the open-loop replay, whose state stays where it fell
  double open_loop_fall_time = 0.0;
  /// [s] wall time of each tick's plant advance (the closed loop's), and of
  /// the whole open-loop replay.
  std::vector<double> plant_seconds;
  double open_loop_seconds = 0.0;
  /// The window shapes assembled and analysed before the loop, from the
  /// first plan's states and footholds, and the wall seconds that took.
  int prepared_shapes = 0;
  double prepare_seconds = 0.0;

  int missedDeadlines() const;
  int assembledWindows() const;        ///< ticks that assembled their window's problem (not prepared)
  int failedSolves() const;            ///< ticks whose solve did not converge
  int elasticStarts() const;           ///< ticks whose window took slack on a held foot's reach row
  double largestStartSlack() const;    ///< [m] the largest slack of those
  SwingCheck worstSwings() const;      ///< over every tick: the largest reach excursion, the lowest clearance
};

/// Why a tick of 1/`rate` seconds cannot drive the loop over `plan` (a rate
/// not finite or not above 0; a tick not a whole number of gait.dt, or
/// longer than the plan), or "" when it can.
std::string rateFault(const Scenario& plan, double rate);
/// Δt_mpc / Δt for a `rate` rateFault accepts.
int tickIntervalsOf(const Scenario& plan, double rate);

/// Throws std::invalid_argument, naming the setting and its value, when the
/// loop cannot run over `plan` so: a scenario with the terrain pass on or
/// durations to optimize (a window replans the durations written), a horizon
/// horizonFault refuses, tick_intervals outside 1 to the plan's intervals,
/// a deadline not finite or below 0, a plant step not finite or not above 0.
void checkClosedLoop(const Scenario& plan, const ClosedLoopSettings& settings);

/// Runs the loop over the whole plan of `scenario`: the first plan from its
/// start state, then one window per tick from the plant's state. A
/// real-time program calls keepFreedMemoryMapped() (freed_memory.h) first:
/// the loop does not set the process's allocator itself. `progress`
/// (if given) is called after every tick. Throws as checkClosedLoop does,
/// before anything is solved.
ClosedLoopRun runClosedLoop(std::shared_ptr<const Scenario> scenario, const SolverOptions& options,
                            const ClosedLoopSettings& settings,
                            const std::function<void(const TickRecord&, int tick_count)>& progress = {});

/// The mean of `forces` over [from, to) [N]: each force times the part of
/// the span its window covers.
Eigen::Vector3d meanForce(const std::vector<ExternalPush>& forces, double from, double to);

}  // namespace kleg
