#include "kleg/core/terrain/no_go_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kleg/core/input/limits.h"

namespace kleg {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Distance from p to the segment [a, b].
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double along = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + along * ab)).norm();
}

/// Whether the closed segments [a, b] and [c, d] share a point.
bool segmentsTouch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) || (d3 == 0 && onSegment(c, d, a)) ||
         (d4 == 0 && onSegment(c, d, b));
}

}  // namespace

NoGoRegion NoGoRegion::circle(const Eigen::Vector2d& center, double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius) || !center.allFinite())
    throw std::invalid_argument("no-go circle: a finite center and a positive radius are needed");
  NoGoRegion region;
  region.shape_ = Shape::circle;
  region.center_ = center;
  region.radius_ = radius;
  return region;
}

NoGoRegion NoGoRegion::polygon(std::vector<Eigen::Vector2d> vertices) {
  const std::string problem = polygonProblem(vertices);
  if (!problem.empty()) throw std::invalid_argument("no-go polygon: " + problem);
  NoGoRegion region;
  region.shape_ = Shape::polygon;
  region.vertices_ = std::move(vertices);
  return region;
}

std::string NoGoRegion::polygonProblem(const std::vector<Eigen::Vector2d>& vertices) {
  const std::size_t n = vertices.size();
  if (n < 3) return "a polygon needs at least 3 vertices, not " + std::to_string(n);
  for (const Eigen::Vector2d& v : vertices)
    if (!v.allFinite()) return "vertices must be finite";
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % n];
    if (a == b) return "vertex " + std::to_string(i) + " repeats the next one";
    twice_area += cross(a, b);
  }
  // Edges i and j that are not neighbours must not meet (a simple polygon).
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segmentsTouch(vertices[i], vertices[(i + 1) % n], vertices[j], vertices[(j + 1) % n]))
        return "edges " + std::to_string(i) + " and " + std::to_string(j) + " cross";
    }
  }
  if (twice_area == 0.0) return "the polygon has no area";
  return "";
}

bool NoGoRegion::contains(double x, double y) const { return distance(x, y) <= 0.0; }

/// Circle: |p − center| − r. Polygon: the distance to the nearest edge, negative
/// when p is inside by the even-odd rule (crossings of a ray in +x).
double NoGoRegion::distance(double x, double y) const {
  const Eigen::Vector2d p(x, y);
  if (shape_ == Shape::circle) return (p - center_).norm() - radius_;
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = false;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[j];
    nearest = std::min(nearest, segmentDistance(p, a, b));
    if ((a.y() > y) != (b.y() > y) && x < a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) inside = !inside;
  }
  return inside ? -nearest : nearest;
}

Eigen::Vector2d NoGoRegion::lowerCorner() const {
  if (shape_ == Shape::circle) return (center_.array() - radius_).matrix();
  Eigen::Vector2d corner = vertices_.front();
  for (const Eigen::Vector2d& v : vertices_) corner = corner.cwiseMin(v);
  return corner;
}

Eigen::Vector2d NoGoRegion::upperCorner() const {
  if (shape_ == Shape::circle) return (center_.array() + radius_).matrix();
  Eigen::Vector2d corner = vertices_.front();
  for (const Eigen::Vector2d& v : vertices_) corner = corner.cwiseMax(v);
  return corner;
}

std::vector<NoGoRegion> loadNoGoRegions(const ConfigNode& environment) {
  std::vector<NoGoRegion> regions;
  if (!environment.has("no_go")) return regions;
  const ConfigNode list = environment["no_go"];
  if (!list.isSequence()) list.fail("must be a list of {circle: [x, y, r]} or {polygon: [[x, y], ...]}");
  // Every cell the terrain pass classifies measures its distance to every
  // edge, and the simplicity test is quadratic: the vertices are counted
  // before any is read.
  std::size_t vertices = 0;
  const auto count = [&](std::size_t more, const ConfigNode& node) {
    vertices += more;
    if (vertices > static_cast<std::size_t>(limits::kNoGoVertices))
      node.fail("the no-go regions have " + std::to_string(vertices) +
                " vertices so far (a circle counts one); at most " + std::to_string(limits::kNoGoVertices) +
                " in all are accepted");
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode entry = list[i];
    entry.allowOnly({"circle", "polygon"});
    if (entry.has("circle") == entry.has("polygon")) entry.fail("needs exactly one of circle or polygon");
    if (entry.has("circle")) {
      count(1, entry);
      const ConfigNode circle = entry["circle"];
      const Eigen::VectorXd c = circle.asVector(3, limits::kCoordinate, "m");
      if (!(c[2] > 0.0)) circle[std::size_t{2}].fail("the radius must be positive");
      regions.push_back(NoGoRegion::circle(c.head<2>(), c[2]));
    } else {
      const ConfigNode polygon = entry["polygon"];
      count(polygon.size(), polygon);
      std::vector<Eigen::Vector2d> corners;
      for (std::size_t k = 0; k < polygon.size(); ++k)
        corners.emplace_back(polygon[k].asVector(2, limits::kCoordinate, "m"));
      const std::string problem = NoGoRegion::polygonProblem(corners);
      if (!problem.empty()) polygon.fail(problem);
      regions.push_back(NoGoRegion::polygon(std::move(corners)));
    }
  }
  return regions;
}

}  // namespace kleg
