#include "kleg/core/model/euler_rotation.h"

#include <cmath>

namespace kleg {
namespace {

using Eigen::Matrix3d;

/// The d-th derivative (d = 0, 1, 2) of the rotation by `angle` about axis
/// `axis` (0 = x, 1 = y, 2 = z).
Matrix3d axisRotation(int axis, double angle, int d) {
  // d/dα of (cos α, sin α) turns (c, s) into (−s, c), twice into (−c, −s).
  double c = std::cos(angle), s = std::sin(angle);
  double one = 1.0;
  for (int k = 0; k < d; ++k) {
    const double previous_c = c;
    c = -s;
    s = previous_c;
    one = 0.0;
  }
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // the plane the rotation turns
  Matrix3d m = Matrix3d::Zero();
  m(axis, axis) = one;
  m(a, a) = c;
  m(a, b) = -s;
  m(b, a) = s;
  m(b, b) = c;
  return m;
}

}  // namespace

EulerRotation::EulerRotation(const Eigen::Vector3d& theta) {
  // factors[axis][d]: the d-th derivative of the factor of θ_axis.
  std::array<std::array<Matrix3d, 3>, 3> factors;
  for (int axis = 0; axis < 3; ++axis)
    for (int d = 0; d < 3; ++d) factors[axis][d] = axisRotation(axis, theta[axis], d);
  const auto product = [&](int d_roll, int d_pitch, int d_yaw) -> Matrix3d {
    return factors[2][d_yaw] * factors[1][d_pitch] * factors[0][d_roll];
  };
  matrix_ = product(0, 0, 0);
  for (int j = 0; j < 3; ++j) {
    std::array<int, 3> order{0, 0, 0};
    ++order[j];
    first_[j] = product(order[0], order[1], order[2]);
    for (int k = j; k < 3; ++k) {
      std::array<int, 3> second = order;
      ++second[k];
      second_[static_cast<std::size_t>(pairIndex(j, k))] = product(second[0], second[1], second[2]);
    }
  }
}

}  // namespace kleg
