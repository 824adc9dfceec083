#pragma once
/// Stepping stones: convex polygons and circles, each with a flat top at its
/// own height, over ground `depth` below zero where no foot may stand,
///   h(x, y) = −depth + Σ_k (height_k + depth) I_k(x, y),
/// with I_k the stone's indicator smoothed across its edge (smooth_edge.h):
/// a polygon's I_k is the product over its sides of S(n_e·p − b_e), a
/// circle's S((r² − |p − c|²)/(2r)), S the C³ unit step over
/// kEdgeSmoothingWidth. Stones do not overlap, so at most the bands of
/// neighbours that touch add up (and S(d) + S(−d) = 1 joins them level). The
/// stones are kept in buckets of a square grid, so a height costs the stones
/// near the point only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/stone.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

class StonesTerrain : public Terrain {
 public:
  /// `stones` not empty and not overlapping, each above −depth; depth > 0 [m].
  StonesTerrain(std::vector<Stone> stones, double depth);

  /// {type: stones, stones: [{polygon: [[x, y], …], height} | {circle: [x, y, r], height}, …], depth (1)}.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "stones"; }
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  Eigen::Matrix2d hessian(double x, double y) const override;
  Eigen::Vector4d thirdDerivatives(double x, double y) const override;
  /// On a stone's flat top: at least half the smoothing band inside its edge.
  bool footholdAllowed(double x, double y) const override;
  bool refusesFootholds() const override { return true; }
  /// Off the stones, the height of the nearest one: the body stands on the
  /// stones, not on the depth between them.
  double standingHeight(double x, double y) const override;

  const std::vector<Stone>& stones() const { return stones_; }
  double depth() const { return depth_; }  ///< [m]
  /// The stones whose box meets `box`, by index, each once.
  std::vector<int> stonesNear(const Eigen::AlignedBox2d& box) const;
  /// The stone that holds p (its edge included), or −1.
  int stoneAt(const Eigen::Vector2d& p) const;
  /// The stone nearest p, and its distance (0 on one) [m].
  std::pair<int, double> nearestStone(const Eigen::Vector2d& p) const;

 private:
  /// h and its derivatives: value, gradient, Hessian, (xxx, xxy, xyy, yyy).
  struct Jet {
    double value = 0.0;
    Eigen::Vector2d d1 = Eigen::Vector2d::Zero();
    Eigen::Matrix2d d2 = Eigen::Matrix2d::Zero();
    Eigen::Vector4d d3 = Eigen::Vector4d::Zero();
  };
  Jet evaluate(const Eigen::Vector2d& p) const;
  /// I_k of one stone at p.
  Jet indicator(const Stone& stone, const Eigen::Vector2d& p) const;

  std::int64_t bucketKey(std::int64_t i, std::int64_t j) const { return i * 4294967296LL + j; }
  Eigen::Vector2i bucketOf(const Eigen::Vector2d& p) const;
  const std::vector<int>& bucket(const Eigen::Vector2i& b) const;

  std::vector<Stone> stones_;
  std::vector<std::vector<HalfPlane>> sides_;  ///< per polygon stone: its inward sides
  double depth_;
  double bucket_size_ = 1.0;  ///< [m]
  std::unordered_map<std::int64_t, std::vector<int>> buckets_;  ///< stones whose band-grown box meets the bucket
  Eigen::AlignedBox2d extent_;  ///< of every stone [m]
};

}  // namespace kleg
