#pragma once
/// The base orientation as roll, pitch, yaw θ = (φ, ϑ, ψ) [rad]:
///
///   R(θ) = R_z(ψ) R_y(ϑ) R_x(φ)
///
/// with its first and second partials. Each factor depends on one angle only,
/// so a partial is the same product with the factors of the differentiated
/// angles replaced by their derivatives.

#include <Eigen/Core>
#include <array>

namespace kleg {

class EulerRotation {
 public:
  explicit EulerRotation(const Eigen::Vector3d& theta);
  /// R(θ) alone, without the partials: what an evaluation of values needs.
  static Eigen::Matrix3d matrixOf(const Eigen::Vector3d& theta);

  /// R(θ).
  const Eigen::Matrix3d& matrix() const { return matrix_; }
  /// ∂R/∂θ_j, j = 0 (roll), 1 (pitch), 2 (yaw).
  const Eigen::Matrix3d& partial(int j) const { return first_[static_cast<std::size_t>(j)]; }
  /// ∂²R/∂θ_j∂θ_k (symmetric in j and k).
  const Eigen::Matrix3d& secondPartial(int j, int k) const {
    return second_[static_cast<std::size_t>(pairIndex(j, k))];
  }

 private:
  /// The six unordered pairs (j, k): 00 11 22 01 02 12.
  static int pairIndex(int j, int k) { return j == k ? j : j + k + 2; }

  Eigen::Matrix3d matrix_;
  std::array<Eigen::Matrix3d, 3> first_;
  std::array<Eigen::Matrix3d, 6> second_;
};

}  // namespace kleg
