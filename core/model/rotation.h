#pragma once
#include <Eigen/Core>
#include <cmath>

namespace kleg {

/// R(ψ): rotation about +z by the heading ψ [rad].
inline Eigen::Matrix3d yawRotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix3d R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

}  // namespace kleg
