#pragma once
/// The air runs of the contact schedule: the maximal stretches of intervals
/// a..b in which a leg is off the ground (swing and flight phases alike).
/// With robot.swing: optimized the foot positions P_λ,j inside a run are
/// variables; the run's ends are the footholds around it, where it has them.

#include <vector>

#include "kleg/core/model/contact_schedule.h"

namespace kleg {

struct AirRun {
  int leg = 0;
  int first = 0;   ///< a, the first interval off the ground
  int last = 0;    ///< b, the last one (inclusive)
  int lift = -1;   ///< the contact run before (its foothold is P_a), −1 if none
  int touch = -1;  ///< the contact run after (its foothold is P_{b+1}), −1 if none

  /// n = b + 1 − a.
  int intervalCount() const { return last + 1 - first; }
  /// A one-interval run goes straight from lift-off to touch-down.
  bool hasVariables() const { return last > first; }
  /// The knots whose P is a variable: a+1..b, and an end without a foothold.
  int firstVariableKnot() const { return lift >= 0 ? first + 1 : first; }
  int lastVariableKnot() const { return touch >= 0 ? last : last + 1; }
  /// Knots this close to an end, max(1, ⌈0.1 n⌉), may be below the clearance.
  int clearanceMargin() const;
  /// min(j − a, b + 1 − j) ≥ clearanceMargin(): P must clear the ground by swing_clearance.
  bool inClearanceWindow(int knot) const;
};

/// max(1, ⌈0.1 n⌉): how many knots at each end of a run of n intervals may
/// pass below the clearance.
int clearanceMargin(int n);
/// Whether knot a + k of a run of n intervals must clear the ground by
/// swing_clearance: min(k, n − k) ≥ clearanceMargin(n).
bool inClearanceWindow(int k, int n);

/// Every air run of `schedule`, ordered by leg, then time.
std::vector<AirRun> airRuns(const ContactSchedule& schedule);

}  // namespace kleg
