#pragma once
/// The reference the tracking costs pull toward, sampled on the knots and
/// intervals of the grid.

#include <Eigen/Core>
#include <vector>

namespace kleg {

/// The reference sampled on the grid.
struct KnotReference {
  std::vector<Eigen::Vector3d> com;      ///< c_ref(t_i), knots
  std::vector<Eigen::Vector3d> lin_mom;  ///< l_d,i = m ċ_ref(t_i)
  std::vector<Eigen::Vector3d> ang_mom;  ///< k_d,i: 0, or for rigid_body R_z(ψ) I_b R_z(ψ)ᵀ (0, 0, ψ̇)
  std::vector<double> yaw;               ///< ψ(t_i)
  std::vector<Eigen::Vector3d> orientation;  ///< θ_d,i = (0, 0, ψ(t_i)) (rigid_body; empty otherwise)
  std::vector<Eigen::Vector3d> footholds;       ///< S_d per contact run
  std::vector<Eigen::Vector3d> external_force;  ///< F_e,i per interval
};

}  // namespace kleg
