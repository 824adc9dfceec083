#pragma once
/// The rotational kinematics of the rigid-body model (docs/model.md), three
/// rows per interval i:
///
///   T(θ_i) (θ_{i+1} − θ_i) − Δt R(θ_i) I_b⁻¹ R(θ_i)ᵀ k_i = 0              (8)
///
/// θ = (roll, pitch, yaw) with R(θ) = R_z R_y R_x, T(θ) the map from their
/// rates to the angular velocity ω = T θ̇ (both world frame), k the angular
/// momentum about the CoM and I_b the body-frame inertia: explicit Euler on
/// θ̇ = T⁻¹ ω with ω = (R I_b Rᵀ)⁻¹ k, written without the inverse of T.
/// Where the phase durations are variables, Δt is the interval's
/// h = d_p/n_p (IntervalStep), and the rows depend on d_p too.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/blocks/interval_constraint.h"
#include "kleg/core/model/layout.h"

namespace kleg {

class OrientationDynamicsConstraint : public IntervalConstraint {
 public:
  /// Intervals [first, end); `body_inertia` is symmetric positive definite [kg m²].
  OrientationDynamicsConstraint(const Layout& layout, const Eigen::Matrix3d& body_inertia, int first, int end);

 protected:
  void valuesAt(int interval, const double* x, double* g) const override;
  void jacobianAt(int interval, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(int interval, const double* x, const double* multipliers, SparseWriter& hessian) const override;
  RowMeaning describeRowAt(int interval, int r) const override;

 private:
  struct Instance {
    int theta, theta_next, k;
    IntervalStep step;  ///< Δt, or h_p = d_p / n_p
  };
  const Instance& at(int interval) const { return instances_[static_cast<std::size_t>(interval - first())]; }

  Eigen::Matrix3d inverse_inertia_;  ///< I_b⁻¹
  std::vector<Instance> instances_;
};

}  // namespace kleg
