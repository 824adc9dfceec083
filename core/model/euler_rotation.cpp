#include "kleg/core/model/euler_rotation.h"

#include <cmath>

namespace kleg {
namespace {

using Eigen::Matrix3d;

/// The d-th derivative (d = 0, 1, 2) of a rotation by α about one axis:
/// `one` on the axis and (c, s) in the plane it turns. d/dα turns (c, s)
/// into (−s, c) and the axis entry 1 into 0.
struct AxisFactor {
  double one, c, s;
};

AxisFactor axisFactor(double c, double s, int d) {
  switch (d) {
    case 0: return {1.0, c, s};
    case 1: return {0.0, -s, c};
    default: return {0.0, -c, -s};
  }
}

/// R_z(yaw) R_y(pitch) R_x(roll) of three axis factors, written out: each
/// factor is zero off its axis and its plane, so the product takes a few
/// dozen multiplications instead of two dense 3 × 3 products.
Matrix3d product(const AxisFactor& x, const AxisFactor& y, const AxisFactor& z) {
  Matrix3d m;
  // R_z R_y, then its columns mixed by R_x.
  const double a00 = z.c * y.c, a01 = -z.s * y.one, a02 = z.c * y.s;
  const double a10 = z.s * y.c, a11 = z.c * y.one, a12 = z.s * y.s;
  const double a20 = -z.one * y.s, a22 = z.one * y.c;  // a21 = 0
  m(0, 0) = x.one * a00;
  m(1, 0) = x.one * a10;
  m(2, 0) = x.one * a20;
  m(0, 1) = x.c * a01 + x.s * a02;
  m(1, 1) = x.c * a11 + x.s * a12;
  m(2, 1) = x.s * a22;
  m(0, 2) = x.c * a02 - x.s * a01;
  m(1, 2) = x.c * a12 - x.s * a11;
  m(2, 2) = x.c * a22;
  return m;
}

}  // namespace

Eigen::Matrix3d EulerRotation::matrixOf(const Eigen::Vector3d& theta) {
  const auto factor = [&](int axis) { return axisFactor(std::cos(theta[axis]), std::sin(theta[axis]), 0); };
  return product(factor(0), factor(1), factor(2));
}

EulerRotation::EulerRotation(const Eigen::Vector3d& theta) {
  // factors[axis][d]: the d-th derivative of the factor of θ_axis.
  std::array<std::array<AxisFactor, 3>, 3> factors;
  for (int axis = 0; axis < 3; ++axis) {
    const double c = std::cos(theta[axis]), s = std::sin(theta[axis]);
    for (int d = 0; d < 3; ++d) factors[axis][d] = axisFactor(c, s, d);
  }
  const auto differentiated = [&](const std::array<int, 3>& order) {
    return product(factors[0][order[0]], factors[1][order[1]], factors[2][order[2]]);
  };
  matrix_ = differentiated({0, 0, 0});
  for (int j = 0; j < 3; ++j) {
    std::array<int, 3> order{0, 0, 0};
    ++order[j];
    first_[j] = differentiated(order);
    for (int k = j; k < 3; ++k) {
      std::array<int, 3> second = order;
      ++second[k];
      second_[static_cast<std::size_t>(pairIndex(j, k))] = differentiated(second);
    }
  }
}

}  // namespace kleg
