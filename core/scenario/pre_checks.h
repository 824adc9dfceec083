#pragma once
/// The pre-checks that need the built gait: what a scenario asks that no plan
/// can give, refused before assembly with one line naming its key
/// (docs/scenario.md, "Checks before the solve").

#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// checkPushesAct, checkMovingStart, checkWeightCanBeCarried,
/// checkReachAtTiming and checkGapCrossing, in that order: the first refusal throws.
void runPreChecks(const Scenario& scenario);

}  // namespace kleg
