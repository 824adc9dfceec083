#include "kleg/core/problem/reference_path.h"

#include <algorithm>

namespace kleg {

MinimumJerkPath::MinimumJerkPath(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double horizon,
                                 double yaw)
    : start_(start), goal_(goal), horizon_(horizon), yaw_(yaw) {}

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

}  // namespace kleg
