#pragma once
/// The robot the closed loop drives, whatever simulates it: each tick it is
/// given the window's plan and the input of its first interval, carries them
/// out over the tick under the forces at the CoM the planner is not told of,
/// and says where it ends up. The centroidal plant (plant.h) is one; a
/// physics engine tracking the plan in joint space is another (MujocoPlant,
/// beside the command line, on tools/simulate).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/scenario/scenario.h"
#include "kleg/replan/plant.h"

namespace kleg {

struct WindowSolve;

class RobotPlant {
 public:
  virtual ~RobotPlant() = default;

  /// The robot at the plan's start, given the first plan and its start state.
  virtual BodyState begin(const WindowSolve& first_plan, const BodyState& planned_start) = 0;
  /// The robot after `intervals` intervals of `plan` from its interval
  /// `interval` (counted from the window's start), over [time, time +
  /// duration) [s], with `input` held (the loop's forces and footholds of
  /// that interval) and each of `forces` acting over its own time window.
  virtual BodyState advance(const WindowSolve& plan, int interval, int intervals, const PlantInput& input,
                            double time, double duration, const std::vector<ExternalPush>& forces) = 0;
  /// Where `leg`'s contact point stands now, for a foot that stays down;
  /// none: where the loop last held it.
  virtual std::optional<Eigen::Vector3d> standingFoot(int /*leg*/) const { return std::nullopt; }
  /// Why the robot can carry on no longer ("base at 0.12 m, below 0.16 m"),
  /// "" while it can.
  virtual std::string fall() const { return ""; }
};

/// The centroidal plant of plant.h behind that face: eqs (1)–(2) with RK4,
/// the input held over the tick.
class CentroidalPlant : public RobotPlant {
 public:
  CentroidalPlant(const Scenario& scenario, double step) : plant_(scenario, step) {}

  BodyState begin(const WindowSolve&, const BodyState& planned_start) override { return state_ = planned_start; }
  BodyState advance(const WindowSolve&, int, int, const PlantInput& input, double time, double duration,
                    const std::vector<ExternalPush>& forces) override {
    return state_ = plant_.advance(state_, input, time, duration, forces);
  }

 private:
  Plant plant_;
  BodyState state_;
};

}  // namespace kleg
