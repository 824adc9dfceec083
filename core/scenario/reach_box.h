#pragma once
/// A leg's reach box along one axis of the heading frame, as the model's
/// reachability rows bound it: r − b ≤ (foot − CoM) ≤ r + b, with r the
/// nominal offset and b the half-range. Shared by the pre-checks and the
/// terrain pass, which both ask where the CoM may stand for a foot.

#include "kleg/core/scenario/robot.h"

namespace kleg {

/// The CoM coordinates [lower, upper] that keep a foot at `foot` in the box of
/// `leg` along `axis` (0: x, 1: y, 2: z of the heading frame) [m].
struct ComSpan {
  double lower = 0.0;
  double upper = 0.0;
};

inline ComSpan comSpanFor(const Leg& leg, int axis, double foot) {
  const double centre = foot - leg.nominal[axis];
  return {centre - leg.range[axis], centre + leg.range[axis]};
}

}  // namespace kleg
