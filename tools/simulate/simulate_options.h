#pragma once
/// The options of a simulation (docs/simulate.md), with their validation.

#include <optional>
#include <string>

#include "kleg/tools/simulate/whole_body_controller.h"

namespace kleg::simulate {

struct SimulationPlan;

/// The controller that tracks the plan: the whole-body QP, or the joint PD baseline.
enum class Controller { kWholeBody, kJointPd };

struct SimulateOptions {
  static constexpr double kStepTolerance = 1e-9;  ///< [s] how far an interval may be from a whole number of steps

  double rate = 1000.0;             ///< [Hz] simulation and control steps per second
  /// μ of the simulated ground; none: the plan's. The whole-body controller
  /// keeps the plan's μ: a robot is not told the floor is other than planned.
  std::optional<double> friction;
  double settle = 0.5;              ///< [s] holding q_0 on the ground before the plan starts
  Controller controller = Controller::kWholeBody;
  double natural_frequency = 3.0;   ///< [Hz] of the joint PD on a leg's share of the body (docs/simulate.md)
  double damping_ratio = 0.3;       ///< of that PD
  /// The whole-body controller's tasks: natural frequencies [Hz] and damping
  /// ratios of acceleration-level feedback, and the weights of its cost.
  WholeBodyGains wbc{{3.0, 1.0}, {3.0, 1.0}, {10.0, 1.0}, {3.0, 1.0}, 100.0, 100.0, 100.0, 1e-2, 1e-2, 1e-6, 0.02};
  double fall_height_fraction = 0.5;  ///< a base below this fraction of its planned height has fallen
  double slip_limit = 0.01;           ///< [m] a stance whose foot travels farther has slipped

  /// Throws InputError naming the option and its value (file: the command
  /// line) for a rate that is not positive or whose step 1/rate does not
  /// divide every interval of `plan` (within 1e-9 s), a friction that is
  /// not positive and finite.
  void validate(const SimulationPlan& plan) const;
  double timestep() const { return 1.0 / rate; }
};

}  // namespace kleg::simulate
