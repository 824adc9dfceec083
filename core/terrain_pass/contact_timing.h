#pragma once
/// When the walk reaches a place, and which legs the gait has on the ground
/// around then. The planner plans poses, not times; the reference times its
/// path with the minimum-jerk profile s(t/T), so a pose whose progress along
/// the walk from start to goal is p is reached near τ = s⁻¹(p). A body pose
/// is acceptable for its footholds when, on some interval near that time,
/// every leg the gait has down finds a foothold: a leg in the air may pass
/// over a gap. The window is as long as the longest time any leg spends in
/// the air, so a path a little longer than the straight line (a detour) is
/// still judged at about the right step.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "kleg/core/model/contact_schedule.h"

namespace kleg {

class ContactTiming {
 public:
  /// The walk runs from `start` to `goal` (distinct) over the schedule's intervals.
  ContactTiming(const ContactSchedule& schedule, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

  /// The interval the walk is on when it reaches p's progress along it.
  int intervalAt(const Eigen::Vector2d& p) const;
  /// The intervals [first, last] within the window around intervalAt(p).
  std::pair<int, int> intervalsNear(const Eigen::Vector2d& p) const;
  /// The legs down on interval i.
  const std::vector<int>& legsDown(int interval) const { return legs_down_[static_cast<std::size_t>(interval)]; }

 private:
  Eigen::Vector2d start_, axis_;
  double length_;
  std::vector<double> progress_;  ///< s(i/N), i = 0 … N
  std::vector<std::vector<int>> legs_down_;
  int window_ = 1;  ///< intervals either side
};

}  // namespace kleg
