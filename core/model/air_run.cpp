#include "kleg/core/model/air_run.h"

#include <algorithm>
#include <cmath>

namespace kleg {

int clearanceMargin(int n) { return std::max(1, static_cast<int>(std::ceil(0.1 * n - 1e-9))); }

bool inClearanceWindow(int k, int n) { return std::min(k, n - k) >= clearanceMargin(n); }

int AirRun::clearanceMargin() const { return kleg::clearanceMargin(intervalCount()); }

bool AirRun::inClearanceWindow(int knot) const { return kleg::inClearanceWindow(knot - first, intervalCount()); }

std::vector<AirRun> airRuns(const ContactSchedule& schedule) {
  std::vector<AirRun> runs;
  const int N = schedule.intervalCount();
  for (int leg = 0; leg < schedule.legCount(); ++leg) {
    for (int i = 0; i < N;) {
      if (schedule.inContact(i, leg)) {
        ++i;
        continue;
      }
      AirRun run;
      run.leg = leg;
      run.first = i;
      while (i < N && !schedule.inContact(i, leg)) ++i;
      run.last = i - 1;
      if (run.first > 0) run.lift = schedule.runAt(run.first - 1, leg);
      if (i < N) run.touch = schedule.runAt(i, leg);
      runs.push_back(run);
    }
  }
  return runs;
}

}  // namespace kleg
