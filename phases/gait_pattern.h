#pragma once
/// Generated gaits (docs/scenario.md): `gait.pattern: {type, cycles, swing,
/// stance, settle, order}` expands into phases for any number of legs.

#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/model/phase.h"

namespace kleg {

struct GaitPatternInfo {
  std::string name;
  std::string legs;     ///< which K it fits, e.g. "any", "4", "even"
  std::string summary;
};

/// Every known pattern, for `kleg list`.
std::vector<GaitPatternInfo> gaitPatterns();

/// The phases of the pattern for a robot with `leg_count` legs; a pattern
/// that does not fit K is an InputError naming the pattern and K.
std::vector<std::shared_ptr<const Phase>> expandGaitPattern(const ConfigNode& pattern, int leg_count);

/// The airborne steps in one cycle of pattern `type` for K legs (a wave: K),
/// so that a pattern's size can be checked before it is expanded; 0 for an
/// unknown type.
std::size_t stepsPerCycle(const std::string& type, int leg_count);


}  // namespace kleg
