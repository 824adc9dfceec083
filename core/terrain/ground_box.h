#pragma once
/// An axis-aligned box in the ground plane: a foothold's safe region, the
/// extent of a grid.

#include <Eigen/Core>

namespace kleg {

/// An axis-aligned box in the ground plane [m].
struct GroundBox {
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();

  bool contains(const Eigen::Vector2d& p) const {
    return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
  }
};

}  // namespace kleg
