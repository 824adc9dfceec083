#include "kleg/core/terrain/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kleg {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

const Eigen::Vector2d& vertex(const Polygon& polygon, std::size_t k) { return polygon[k % polygon.size()]; }

/// How far b lies outside the farthest of a's sides: positive when that side
/// separates them, −(the depth of the overlap along it) when none does.
double separation(const Polygon& a, const Polygon& b) {
  double best = -std::numeric_limits<double>::infinity();
  for (const HalfPlane& side : insetSides(a)) {
    double deepest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& v : b) deepest = std::min(deepest, -side.distance(v));
    best = std::max(best, deepest);
  }
  return best;
}

}  // namespace

double doubleArea(const Polygon& polygon) {
  double sum = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) sum += cross(polygon[k], vertex(polygon, k + 1));
  return sum;
}

bool isConvexCounterClockwise(const Polygon& polygon, double tolerance) {
  if (polygon.size() < 3) return false;
  double turning = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d a = vertex(polygon, k + 1) - polygon[k], b = vertex(polygon, k + 2) - vertex(polygon, k + 1);
    if (!(cross(a, b) > tolerance * a.norm() * b.norm())) return false;
    turning += std::atan2(cross(a, b), a.dot(b));
  }
  // Left turns all the way that add up to more than one turn wind twice (a star).
  return turning < 2.0 * M_PI + 1e-6;
}

std::vector<HalfPlane> insetSides(const Polygon& polygon, double inset) {
  std::vector<HalfPlane> sides;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d edge = vertex(polygon, k + 1) - polygon[k];
    HalfPlane side;
    side.normal = Eigen::Vector2d(-edge.y(), edge.x()).normalized();  // to the left: inward
    side.offset = side.normal.dot(polygon[k]) + inset;
    sides.push_back(side);
  }
  return sides;
}

Polygon clip(const Polygon& polygon, const HalfPlane& side) {
  Polygon kept;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = vertex(polygon, k + 1);
    const double da = side.distance(a), db = side.distance(b);
    if (da >= 0.0) kept.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) kept.push_back(a + (da / (da - db)) * (b - a));
  }
  return kept;
}

Polygon clip(Polygon polygon, const std::vector<HalfPlane>& sides) {
  for (const HalfPlane& side : sides) {
    if (polygon.empty()) break;
    polygon = clip(polygon, side);
  }
  return polygon;
}

Eigen::Vector2d nearestPoint(const Polygon& polygon, const Eigen::Vector2d& p) {
  if (polygon.size() == 1) return polygon.front();
  bool inside = polygon.size() >= 3;
  for (std::size_t k = 0; k < polygon.size() && inside; ++k)
    inside = cross(vertex(polygon, k + 1) - polygon[k], p - polygon[k]) >= 0.0;
  if (inside) return p;
  Eigen::Vector2d best = polygon.front();
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d edge = vertex(polygon, k + 1) - a;
    const double length2 = edge.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(edge) / length2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + t * edge;
    if ((q - p).squaredNorm() < nearest) nearest = (q - p).squaredNorm(), best = q;
  }
  return best;
}

Polygon inscribedPolygon(const Eigen::Vector2d& center, double radius, int corners) {
  Polygon polygon;
  for (int k = 0; k < corners; ++k) {
    const double angle = 2.0 * M_PI * k / corners;
    polygon.push_back(center + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return polygon;
}

bool overlap(const Polygon& a, const Polygon& b, double tolerance) {
  // Separating axes: for convex polygons the edge normals of both suffice.
  return separation(a, b) < -tolerance && separation(b, a) < -tolerance;
}

}  // namespace kleg
