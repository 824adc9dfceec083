#pragma once
/// Which legs touch the ground on which interval, and the contact runs: the
/// maximal stretches of consecutive intervals a leg stays down. Each run has
/// one foothold, since the foot does not slide.

#include <memory>
#include <vector>

#include "kleg/core/model/phase.h"

namespace kleg {

struct ContactRun {
  int leg = 0;
  int first = 0;  ///< first interval
  int last = 0;   ///< last interval, inclusive

  /// The middle of the time the run covers, t_mid = (first + last + 1)Δt/2 [s].
  double middleTime(double dt) const { return (first + last + 1) * dt / 2.0; }
};

class ContactSchedule {
 public:
  ContactSchedule(const std::vector<PhaseSpan>& spans, int leg_count, int interval_count);

  int legCount() const { return leg_count_; }
  int intervalCount() const { return interval_count_; }
  bool inContact(int interval, int leg) const { return runAt(interval, leg) >= 0; }
  /// Index into runs() of the run holding `leg` down on `interval`, or −1.
  int runAt(int interval, int leg) const { return run_at_[static_cast<std::size_t>(interval * leg_count_ + leg)]; }
  /// Ordered by leg, then time.
  const std::vector<ContactRun>& runs() const { return runs_; }
  std::vector<int> legsInContact(int interval) const;

 private:
  int leg_count_;
  int interval_count_;
  std::vector<ContactRun> runs_;
  std::vector<int> run_at_;
};

/// Lays the phases of a gait end to end on the grid of `dt`.
std::vector<PhaseSpan> phaseSpans(const std::vector<std::shared_ptr<const Phase>>& phases, double dt,
                                  int leg_count);

}  // namespace kleg
