#pragma once
/// A small quadruped gait with every kind of air run, for the tests of
/// optimized swings: dt 0.05, N = 12. Leg RH (3) is up on intervals 0..1
/// (from the start: a free first end), the trot pair [0, 3] down on 2..5
/// (legs 1 and 2 up), all down on 6, leg LF (0) up on 7 alone (a one-interval
/// run), all down on 8, then leg RF (1) up on 9..11 (to the end: a free last
/// end, P_N).

#include <string>

#include "support/test_scenarios.h"

namespace kleg::test {

/// The scenario: quadrupedRobot's with `robot.swing: swing` (none if empty),
/// walking 0.3 m forward on the gait above.
inline std::string smallSwingGait(const std::string& swing) {
  return quadrupedRobot(30.0, swing.empty() ? "" : "  swing: " + swing + "\n") +
         "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\ngait:\n"
         "  dt: 0.05\n"
         "  phases:\n"
         "    - {type: swing, leg: 3, duration: 0.1}\n"
         "    - {type: support, legs: [0, 3], duration: 0.2}\n"
         "    - {type: stance, duration: 0.05}\n"
         "    - {type: swing, leg: 0, duration: 0.05}\n"
         "    - {type: stance, duration: 0.05}\n"
         "    - {type: swing, leg: 1, duration: 0.15}\n";
}

}  // namespace kleg::test
