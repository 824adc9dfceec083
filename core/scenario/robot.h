#pragma once
/// The robot as the centroidal model sees it: a point mass with K legs, each
/// a foot that can reach a box around its nominal position.

#include <Eigen/Core>
#include <optional>
#include <limits>
#include <string>
#include <vector>

namespace kleg {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Leg {
  std::string name;
  Eigen::Vector3d nominal = Eigen::Vector3d::Zero();  ///< foot relative to CoM, body frame [m]
  Eigen::Vector3d range = Eigen::Vector3d::Zero();    ///< half-widths of the reachable box [m]
};

/// Where the swing feet come from (robot.swing): drawn after the solve, or
/// positions P_λ,j the NLP optimizes (docs/model.md, "Optimized swings").
enum class SwingMode { drawn, optimized };

struct Robot {
  double mass = 0.0;                      ///< [kg]
  double nominal_height = 0.0;            ///< CoM above terrain [m]
  double max_normal_force = kInfinity;    ///< per foot [N]; infinite when not given
  double swing_height = 0.08;             ///< foot clearance of the swing path in the output [m]
  SwingMode swing = SwingMode::drawn;     ///< robot.swing
  double swing_clearance = 0.03;          ///< optimized swings: P^z above the swing terrain mid-swing [m]
  /// I_b, the body-frame inertia about the CoM [kg m²]: symmetric positive
  /// definite; read by the rigid_body model only.
  std::optional<Eigen::Matrix3d> inertia;
  std::vector<Leg> legs;

  int legCount() const { return static_cast<int>(legs.size()); }
  bool hasMaxNormalForce() const { return max_normal_force < kInfinity; }
  bool optimizesSwings() const { return swing == SwingMode::optimized; }
};

}  // namespace kleg
