#include "kleg/core/model/reference_path.h"

#include <algorithm>

namespace kleg {

MinimumJerkPath::MinimumJerkPath(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double horizon,
                                 double start_yaw, double goal_yaw)
    : start_(start), goal_(goal), horizon_(horizon), start_yaw_(start_yaw), goal_yaw_(goal_yaw) {}

double MinimumJerkPath::s(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

double MinimumJerkPath::sPrime(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return tau * tau * (30.0 - 60.0 * tau + 30.0 * tau * tau);
}

Eigen::Vector3d MinimumJerkPath::position(double t) const {
  return start_ + (goal_ - start_) * s(t / horizon_);
}

Eigen::Vector3d MinimumJerkPath::velocity(double t) const {
  return (goal_ - start_) * sPrime(t / horizon_) / horizon_;
}

double MinimumJerkPath::yaw(double t) const {
  // Without a turn the heading is exactly ψ_goal, not ψ_goal + 0·s.
  if (start_yaw_ == goal_yaw_) return goal_yaw_;
  return start_yaw_ + (goal_yaw_ - start_yaw_) * s(t / horizon_);
}

double MinimumJerkPath::yawRate(double t) const {
  return (goal_yaw_ - start_yaw_) * sPrime(t / horizon_) / horizon_;
}

}  // namespace kleg
