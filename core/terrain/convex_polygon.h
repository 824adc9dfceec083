#pragma once
/// Convex polygons in the ground plane, counter-clockwise: what a stepping
/// stone is, what is left of it inside a leg's reach boxes, and the point of
/// it nearest a foot's nominal place.

#include <Eigen/Core>
#include <vector>

namespace kleg {

using Polygon = std::vector<Eigen::Vector2d>;

/// The half-plane n·p ≥ offset, n a unit vector.
struct HalfPlane {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  double offset = 0.0;  ///< [m]

  double distance(const Eigen::Vector2d& p) const { return normal.dot(p) - offset; }  ///< signed, inside ≥ 0 [m]
};

/// Twice the signed area: positive for a counter-clockwise polygon [m²].
double doubleArea(const Polygon& polygon);

/// Whether every corner turns left (cross product of consecutive edges
/// above `tolerance` times their lengths): convex and counter-clockwise,
/// without repeated or collinear vertices.
bool isConvexCounterClockwise(const Polygon& polygon, double tolerance = 1e-9);

/// The inward half-planes of a convex counter-clockwise polygon's edges,
/// each moved inward by `inset` [m]; edge e runs from vertex e to e + 1.
std::vector<HalfPlane> insetSides(const Polygon& polygon, double inset = 0.0);

/// What is left of a convex polygon in the half-plane (Sutherland–Hodgman):
/// convex, counter-clockwise, possibly empty.
Polygon clip(const Polygon& polygon, const HalfPlane& side);

/// The polygon inside all sides; empty when they leave nothing of it.
Polygon clip(Polygon polygon, const std::vector<HalfPlane>& sides);

/// The point of a non-empty convex polygon nearest p: p itself inside.
Eigen::Vector2d nearestPoint(const Polygon& polygon, const Eigen::Vector2d& p);

/// The regular polygon of `corners` corners inscribed in the circle.
Polygon inscribedPolygon(const Eigen::Vector2d& center, double radius, int corners);

/// Whether two convex polygons share interior points (more than `tolerance`
/// deep on every separating axis candidate) [m].
bool overlap(const Polygon& a, const Polygon& b, double tolerance = 1e-9);

}  // namespace kleg
