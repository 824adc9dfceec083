#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace kleg {

/// R(ψ): rotation about +z by the heading ψ [rad].
inline Eigen::Matrix3d yawRotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix3d R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

/// [v]×, the matrix with [v]× w = v × w.
inline Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace kleg
