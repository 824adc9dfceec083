#pragma once
/// A plant of the receding-horizon loop that is a simulated robot: what
/// `kleg mpc` reports of it beyond the loop's states (mujoco_plant.h is the
/// one there is).

#include "kleg/replan/robot_plant.h"
#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation.h"
#include "kleg/tools/simulate/simulation_plan.h"

namespace kleg::simulate {

class SimulatedPlant : public RobotPlant {
 public:
  /// What was simulated (begin must have run): the samples at every interval
  /// tracked, each against the plan of its tick, and the summary.
  virtual SimulationRun finish() = 0;
  /// The first plan's first intervals, as the simulator was set down on:
  /// the legs and joints of the reports.
  virtual const SimulationPlan& firstPlan() const = 0;
  virtual const SimulateOptions& options() const = 0;
  /// [s] wall time of the joint-space passes, over every tick.
  virtual double passSeconds() const = 0;
};

}  // namespace kleg::simulate
