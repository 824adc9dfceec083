#pragma once
/// One stepping stone: a convex polygon (counter-clockwise) or a circle in
/// the ground plane, with the height of its flat top.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kleg/core/terrain/convex_polygon.h"

namespace kleg {

/// Corners of the polygon inscribed in a circular stone where a polygon is
/// needed (the room a reach box leaves on it): it lies inside the circle and
/// misses it by r(1 − cos(π/32)) ≈ 0.5 % of r at most.
constexpr int kCircleCorners = 32;

struct Stone {
  enum class Shape { polygon, circle };
  Shape shape = Shape::polygon;
  Polygon vertices;                                  ///< polygon: convex, counter-clockwise [m]
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< circle [m]
  double radius = 0.0;                               ///< circle [m]
  double height = 0.0;                               ///< of its top [m]

  /// Signed distance from p to the stone's edge, positive inside: exact for
  /// a circle and inside a polygon; outside a polygon, the largest distance
  /// beyond one of its sides (no more than the true distance) [m].
  double inside(const Eigen::Vector2d& p) const;
  /// The stone shrunk by `inset` as a polygon (a circle's inscribed one);
  /// empty when nothing is left.
  Polygon insetPolygon(double inset) const;
  /// Whether an inset of `inset` leaves room on the stone: a circle's radius,
  /// a polygon's largest inscribed circle exceed it.
  bool hasRoomFor(double inset) const;
  /// The world-axis box around the stone [m].
  Eigen::AlignedBox2d bounds() const;
};

/// Whether two stones share interior points.
bool overlap(const Stone& a, const Stone& b);

}  // namespace kleg
