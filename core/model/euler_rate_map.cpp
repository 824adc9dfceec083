#include "kleg/core/model/euler_rate_map.h"

#include <cmath>

namespace kleg {

EulerRateMap::EulerRateMap(const Eigen::Vector3d& theta) {
  const double cp = std::cos(theta[1]), sp = std::sin(theta[1]);  // pitch ϑ
  const double cy = std::cos(theta[2]), sy = std::sin(theta[2]);  // yaw ψ
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  matrix_ << cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0;

  // Only the first column depends on ϑ; the first two on ψ.
  Eigen::Matrix3d d_pitch = zero, d_yaw = zero;
  d_pitch.col(0) << -cy * sp, -sy * sp, -cp;
  d_yaw.col(0) << -sy * cp, cy * cp, 0.0;
  d_yaw.col(1) << -cy, -sy, 0.0;
  first_ = {zero, d_pitch, d_yaw};

  Eigen::Matrix3d pitch_pitch = zero, pitch_yaw = zero, yaw_yaw = zero;
  pitch_pitch.col(0) << -cy * cp, -sy * cp, sp;
  pitch_yaw.col(0) << sy * sp, -cy * sp, 0.0;
  yaw_yaw.col(0) << -cy * cp, -sy * cp, 0.0;
  yaw_yaw.col(1) << sy, -cy, 0.0;
  second_.fill(zero);
  second_[3 * 1 + 1] = pitch_pitch;
  second_[3 * 1 + 2] = second_[3 * 2 + 1] = pitch_yaw;
  second_[3 * 2 + 2] = yaw_yaw;
}

}  // namespace kleg
