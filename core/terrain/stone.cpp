#include "kleg/core/terrain/stone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kleg {

double Stone::inside(const Eigen::Vector2d& p) const {
  if (shape == Shape::circle) return radius - (p - center).norm();
  double nearest = std::numeric_limits<double>::infinity();
  for (const HalfPlane& side : insetSides(vertices)) nearest = std::min(nearest, side.distance(p));
  return nearest;
}

Polygon Stone::insetPolygon(double inset) const {
  if (shape == Shape::circle)
    return radius > inset ? inscribedPolygon(center, radius - inset, kCircleCorners) : Polygon{};
  return clip(vertices, insetSides(vertices, inset));
}

bool Stone::hasRoomFor(double inset) const {
  if (shape == Shape::circle) return radius > inset;
  const Polygon left = insetPolygon(inset);
  return left.size() >= 3 && doubleArea(left) > 0.0;
}

Eigen::AlignedBox2d Stone::bounds() const {
  if (shape == Shape::circle)
    return {center - Eigen::Vector2d::Constant(radius), center + Eigen::Vector2d::Constant(radius)};
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& v : vertices) box.extend(v);
  return box;
}

bool overlap(const Stone& a, const Stone& b) {
  constexpr double kTouching = 1e-9;  // stones may share an edge or a point [m]
  if (a.shape == Stone::Shape::circle && b.shape == Stone::Shape::circle)
    return (a.center - b.center).norm() < a.radius + b.radius - kTouching;
  if (a.shape == Stone::Shape::polygon && b.shape == Stone::Shape::polygon)
    return overlap(a.vertices, b.vertices, kTouching);
  const Stone& circle = a.shape == Stone::Shape::circle ? a : b;
  const Stone& polygon = a.shape == Stone::Shape::circle ? b : a;
  const double distance = (nearestPoint(polygon.vertices, circle.center) - circle.center).norm();
  return polygon.inside(circle.center) > 0.0 || distance < circle.radius - kTouching;
}

}  // namespace kleg
