#pragma once
/// Whether a generated gait is the gait its name says on this robot. The
/// patterns pick legs by index (legs listed front to back, left before right:
/// LF, RF, LH, RH), so a robot listed another way gets another gait under the
/// same name: RF, LF, LH, RH turns the trot into a pace. Decided by the
/// geometry of the nominal feet; the gait is refused, not remapped, so that a
/// scenario means one gait to every reader of it.

#include "kleg/core/input/config_node.h"
#include "kleg/core/model/phase.h"
#include "kleg/core/scenario/robot.h"

#include <memory>
#include <vector>

namespace kleg {

/// For trot, pace, bound and tripod (not `alternating`, which is defined by
/// index for any even K): InputError at gait.pattern
/// `type` naming the support whose legs lie otherwise than the name says and
/// the order to list them in. A foot on the body's centre line (no side) or
/// level with another (no row) decides nothing and passes.
void checkPatternGeometry(const ConfigNode& pattern, const std::vector<std::shared_ptr<const Phase>>& phases,
                          const Robot& robot);

}  // namespace kleg
