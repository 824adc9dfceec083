#include "kleg/core/scenario/pre_checks.h"

#include "kleg/core/scenario/gap_check.h"
#include "kleg/core/scenario/reach_check.h"
#include "kleg/core/scenario/weight_support_check.h"

namespace kleg {

void runPreChecks(const Scenario& scenario) {
  checkPushesAct(scenario);
  checkMovingStart(scenario);
  checkWeightCanBeCarried(scenario);
  checkReachAtTiming(scenario);
  checkGapCrossing(scenario);
}

}  // namespace kleg
