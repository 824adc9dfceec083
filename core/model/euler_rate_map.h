#pragma once
/// The map from roll-pitch-yaw rates to the angular velocity in the world
/// frame, ω = T(θ) θ̇, for R(θ) = R_z(ψ) R_y(ϑ) R_x(φ) (euler_rotation.h):
///
///   T(θ) = [[cψ cϑ, −sψ, 0],
///           [sψ cϑ,  cψ, 0],
///           [ −sϑ,    0, 1]]
///
/// Its columns are the world axes of the roll, pitch and yaw joints:
/// R_z R_y e_x, R_z e_y and e_z. T does not depend on the roll, and it is
/// singular at ϑ = ±π/2.

#include <Eigen/Core>
#include <array>

namespace kleg {

class EulerRateMap {
 public:
  explicit EulerRateMap(const Eigen::Vector3d& theta);

  /// T(θ).
  const Eigen::Matrix3d& matrix() const { return matrix_; }
  /// ∂T/∂θ_j (zero for j = 0, the roll).
  const Eigen::Matrix3d& partial(int j) const { return first_[static_cast<std::size_t>(j)]; }
  /// ∂²T/∂θ_j∂θ_k.
  const Eigen::Matrix3d& secondPartial(int j, int k) const { return second_[static_cast<std::size_t>(3 * j + k)]; }

 private:
  Eigen::Matrix3d matrix_;
  std::array<Eigen::Matrix3d, 3> first_;
  std::array<Eigen::Matrix3d, 9> second_;
};

}  // namespace kleg
