#pragma once
/// A rectangle in the ground plane turned to a direction: the points
/// origin + s·axis + t·normal with lower ≤ (s, t) ≤ upper. The terrain pass
/// plans in one laid along the walk, so that a diagonal walk needs no more
/// ground than the same walk along x.

#include <Eigen/Core>
#include <array>

#include "kleg/core/terrain/ground_box.h"

namespace kleg {

struct OrientedBox {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  ///< unit length
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  ///< (s, t) [m]
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();  ///< (s, t) [m]

  Eigen::Vector2d normal() const { return {-axis.y(), axis.x()}; }

  /// (s, t) of a point.
  Eigen::Vector2d local(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - origin;
    return {d.dot(axis), d.dot(normal())};
  }
  Eigen::Vector2d world(const Eigen::Vector2d& st) const { return origin + st.x() * axis + st.y() * normal(); }

  bool contains(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d st = local(p);
    return (st.array() >= lower.array()).all() && (st.array() <= upper.array()).all();
  }

  /// Counter-clockwise.
  std::array<Eigen::Vector2d, 4> corners() const {
    return {world(lower), world({upper.x(), lower.y()}), world(upper), world({lower.x(), upper.y()})};
  }

  /// The smallest world-axis box around it.
  GroundBox bounds() const {
    GroundBox box{origin, origin};
    for (const Eigen::Vector2d& p : corners()) {
      box.lower = box.lower.cwiseMin(p);
      box.upper = box.upper.cwiseMax(p);
    }
    return box;
  }

  /// The same box with every side moved out by `margin` [m].
  OrientedBox grown(double margin) const {
    return {origin, axis, lower - Eigen::Vector2d::Constant(margin), upper + Eigen::Vector2d::Constant(margin)};
  }
};

}  // namespace kleg
