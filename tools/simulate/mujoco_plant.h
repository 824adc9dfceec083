#pragma once
/// MuJoCo as the plant of the receding-horizon loop (`kleg mpc --plant
/// mujoco`, docs/simulate.md): each tick the window's plan over the tick,
/// forces, footholds and its configurations in joint space (the pass of
/// docs/outputs.md over the tick's knots), is tracked by the simulator's
/// controller at its rate; the state the next window starts from is the
/// simulated robot's centroidal state, the stance feet where they stand.
/// The pushes act on the base.

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/scenario/scenario.h"
#include "kleg/tools/simulate/simulated_plant.h"
#include "kleg/tools/simulate/simulation.h"

namespace kleg {
class JointSpacePass;
}

namespace kleg::simulate {

class MujocoPlant : public SimulatedPlant {
 public:
  /// `scenario` has a URDF robot on flat ground (mpcPlantFault says why
  /// not); the simulator is built at begin.
  MujocoPlant(std::shared_ptr<const Scenario> scenario, const SimulateOptions& options);
  ~MujocoPlant() override;

  BodyState begin(const WindowSolve& first_plan, const BodyState& planned_start) override;
  BodyState advance(const WindowSolve& plan, int interval, int intervals, const PlantInput& input, double time,
                    double duration, const std::vector<ExternalPush>& forces) override;
  /// The foot sphere's lowest point, on the ground plane.
  std::optional<Eigen::Vector3d> standingFoot(int leg) const override;
  std::string fall() const override;

  SimulationRun finish() override;
  const SimulationPlan& firstPlan() const override { return first_; }
  const SimulateOptions& options() const override { return options_; }
  double passSeconds() const override { return pass_seconds_; }

 private:
  /// Intervals [interval, interval + intervals) of `plan`, with the knot
  /// after them for the velocities, in joint space, at the first plan's
  /// CoM height.
  SimulationPlan tickPlan(const WindowSolve& plan, int interval, int intervals);
  BodyState measured() const;

  std::shared_ptr<const Scenario> scenario_;
  SimulateOptions options_;
  std::unique_ptr<JointSpacePass> pass_;
  SimulationPlan first_;                 ///< the first plan's first interval, set down on
  std::vector<double> height_;           ///< [m] the first plan's c^z at each knot
  int first_knot_ = 0;                   ///< the first plan's knot 0 on the whole plan's grid
  std::deque<SimulationPlan> followed_;  ///< the tick's plan, followed now (and the one before, until then)
  std::unique_ptr<Simulator> simulator_;
  double pass_seconds_ = 0.0;
};

/// Why `scenario` cannot run on MuJoCo as mpc's plant, "" when it can: a
/// robot without robot.urdf, terrain other than flat.
std::string mpcPlantFault(const Scenario& scenario);

}  // namespace kleg::simulate
