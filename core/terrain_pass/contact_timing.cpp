#include "kleg/core/terrain_pass/contact_timing.h"

#include <algorithm>

#include "kleg/core/model/reference_path.h"

namespace kleg {

ContactTiming::ContactTiming(const ContactSchedule& schedule, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal)
    : start_(start), length_((goal - start).norm()) {
  axis_ = (goal - start) / length_;
  const int N = schedule.intervalCount();
  for (int i = 0; i <= N; ++i) progress_.push_back(MinimumJerkPath::s(static_cast<double>(i) / N));
  for (int i = 0; i < N; ++i) legs_down_.push_back(schedule.legsInContact(i));
  // The longest stretch any leg spends in the air between two contacts.
  for (int leg = 0; leg < schedule.legCount(); ++leg) {
    int up = 0;
    for (int i = 0; i < N; ++i) {
      up = schedule.inContact(i, leg) ? 0 : up + 1;
      window_ = std::max(window_, up);
    }
  }
}

int ContactTiming::intervalAt(const Eigen::Vector2d& p) const {
  const double along = std::clamp((p - start_).dot(axis_) / length_, 0.0, 1.0);
  const auto after = std::upper_bound(progress_.begin(), progress_.end(), along);
  const int i = static_cast<int>(after - progress_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(legs_down_.size()) - 1);
}

std::pair<int, int> ContactTiming::intervalsNear(const Eigen::Vector2d& p) const {
  const int i = intervalAt(p), last = static_cast<int>(legs_down_.size()) - 1;
  return {std::max(0, i - window_), std::min(last, i + window_)};
}

}  // namespace kleg
