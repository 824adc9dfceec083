#pragma once
/// Scenario texts the tests build problems from, and the one-liners that
/// turn them into assembled problems.

#include <memory>
#include <string>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/input/error.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/phases/scenario_loader.h"

namespace kleg::test {

/// The legs block of a quadruped (LF, RF, LH, RH).
inline std::string quadrupedRobot(double mass = 30.0, const std::string& extra = "") {
  return "robot:\n"
         "  mass: " + std::to_string(mass) + "\n"
         "  nominal_height: 0.45\n" + extra +
         "  legs:\n"
         "    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
         "    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
         "    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
         "    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}\n";
}

/// A quadruped with the given gait section body (indented two spaces) and task.
inline std::string quadrupedScenario(const std::string& gait, const std::string& goal = "[0.3, 0.0]",
                                     const std::string& extra = "") {
  return quadrupedRobot() +
         "task: {start: [0.0, 0.0], goal: " + goal + "}\n"
         "gait:\n" + gait + extra;
}

/// The gait section body of smallTrot.
inline std::string smallTrotGait(double dt = 0.05) {
  return "  dt: " + std::to_string(dt) +
         "\n"
         "  phases:\n"
         "    - {type: stance, duration: 0.2}\n"
         "    - {type: support, legs: [0, 3], duration: 0.3}\n"
         "    - {type: support, legs: [1, 2], duration: 0.3}\n"
         "    - {type: stance, duration: 0.2}\n";
}

/// The gait section of a 1.6 s trot at dt 0.02: stance 0.2, three cycles
/// of trot pairs of 0.2 s, stance 0.2 (the receding-horizon tests' walk).
inline std::string threeCycleTrotGait() {
  return "  dt: 0.02\n"
         "  phases:\n"
         "    - {type: stance, duration: 0.2}\n"
         "    - {type: support, legs: [0, 3], duration: 0.2}\n"
         "    - {type: support, legs: [1, 2], duration: 0.2}\n"
         "    - {type: support, legs: [0, 3], duration: 0.2}\n"
         "    - {type: support, legs: [1, 2], duration: 0.2}\n"
         "    - {type: support, legs: [0, 3], duration: 0.2}\n"
         "    - {type: support, legs: [1, 2], duration: 0.2}\n"
         "    - {type: stance, duration: 0.2}\n";
}

/// Stance 0.2, trot pair, trot pair, stance 0.2 at dt 0.05 (1 s).
inline std::string smallTrot(double dt = 0.05) { return quadrupedScenario(smallTrotGait(dt)); }

/// Standing still: start == goal, one stance phase.
inline std::string standingStill(double duration = 0.4) {
  return quadrupedScenario("  dt: 0.05\n  phases:\n    - {type: stance, duration: " + std::to_string(duration) + "}\n",
                           "[0.0, 0.0]");
}

inline std::shared_ptr<const Scenario> scenarioFrom(const std::string& yaml, const std::string& file = "test.yaml") {
  return std::make_shared<Scenario>(loadScenario(ConfigNode::loadString(yaml, file)));
}

inline PlanningProblem problemFrom(const std::string& yaml) { return assemble(scenarioFrom(yaml)); }

/// The message a scenario is refused with, or empty when it loads.
inline std::string refusalOf(const std::string& yaml) {
  try {
    scenarioFrom(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The contact schedule assemble() builds for the scenario.
inline ContactSchedule scheduleOf(const Scenario& s) {
  return ContactSchedule(phaseSpans(s.gait.phases, s.gait.dt, s.robot.legCount()), s.robot.legCount(),
                         s.gait.intervalCount());
}

}  // namespace kleg::test
