#pragma once
/// Before assembly: can the feet carry the weight at all? With final.rest the
/// body ends with the vertical momentum it started with less what it had, so
/// over the horizon the feet's vertical impulse must equal the weight's less
/// the pushes' (eq 6 summed). Each foot down gives at most f_max of it; a
/// gait whose feet cannot give that much has no plan, whatever else holds.

#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// The vertical impulses over the plan's intervals [N s]: what the weight less
/// the pushes and the start's upward momentum ask of the feet, and the most
/// the feet can give (infinite without a force limit).
struct VerticalImpulse {
  double needed = 0.0;
  double most = 0.0;
  double foot_seconds = 0.0;  ///< Σ_i h_i |C(i)|: how long feet are down, summed over the feet [s]
};

/// Zero needed when the check does not apply: without final.rest (the body
/// may end falling) or with optimized durations (h_i are variables).
VerticalImpulse verticalImpulse(const Scenario& scenario);

/// Once the gait is built: InputError at robot.max_normal_force (or robot,
/// when the limit is derived from a URDF) naming the impulses, the force
/// that would carry the weight, and what to change, when most < needed.
void checkWeightCanBeCarried(const Scenario& scenario);

}  // namespace kleg
