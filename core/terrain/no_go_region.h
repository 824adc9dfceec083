#pragma once
/// Places where neither body nor feet may go (`environment.no_go`): circles
/// and simple polygons in the ground plane, with a signed distance so that a
/// planner can keep a margin.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/input/config_node.h"

namespace kleg {

class NoGoRegion {
 public:
  enum class Shape { circle, polygon };

  /// radius > 0 [m]; otherwise std::invalid_argument.
  static NoGoRegion circle(const Eigen::Vector2d& center, double radius);
  /// A simple polygon (≥ 3 vertices, no repeated consecutive vertex, no two
  /// edges crossing, non-zero area), in either orientation; otherwise
  /// std::invalid_argument.
  static NoGoRegion polygon(std::vector<Eigen::Vector2d> vertices);

  Shape shape() const { return shape_; }
  const Eigen::Vector2d& center() const { return center_; }             ///< circle [m]
  double radius() const { return radius_; }                             ///< circle [m]
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }  ///< polygon [m]

  /// Inside or on the boundary: distance(x, y) ≤ 0.
  bool contains(double x, double y) const;
  /// Signed Euclidean distance to the boundary [m], negative inside.
  double distance(double x, double y) const;
  /// Lower-left and upper-right corners of the bounding box [m].
  Eigen::Vector2d lowerCorner() const;
  Eigen::Vector2d upperCorner() const;

  /// Why `vertices` is not a valid polygon, or "" when it is.
  static std::string polygonProblem(const std::vector<Eigen::Vector2d>& vertices);

 private:
  NoGoRegion() = default;

  Shape shape_ = Shape::circle;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double radius_ = 0.0;
  std::vector<Eigen::Vector2d> vertices_;
};

/// Reads `no_go` of the environment node: a list of {circle: [x, y, r]} or
/// {polygon: [[x, y], …]}. Empty when the key is absent; InputError on a bad entry.
std::vector<NoGoRegion> loadNoGoRegions(const ConfigNode& environment);

}  // namespace kleg
