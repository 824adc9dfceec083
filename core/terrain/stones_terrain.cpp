#include "kleg/core/terrain/stones_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kleg/core/input/error.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/terrain/smooth_edge.h"

namespace kleg {
namespace {

/// The index of ∂³/∂p_i∂p_j∂p_k in (xxx, xxy, xyy, yyy): how many are y.
int third(int i, int j, int k) { return i + j + k; }

Stone loadStone(const ConfigNode& node) {
  if (!node.isMap()) node.fail("must be a mapping: {polygon: [[x, y], …], height} or {circle: [x, y, r], height}");
  const bool polygon = node.has("polygon"), circle = node.has("circle");
  if (polygon == circle) node.fail("needs exactly one of polygon: [[x, y], …] and circle: [x, y, r]");
  node.allowOnly({polygon ? "polygon" : "circle", "height"});
  Stone stone;
  stone.height = node["height"].magnitude(limits::kCoordinate, "m");
  if (circle) {
    const ConfigNode c = node["circle"];
    const Eigen::VectorXd v = c.asVector(3, limits::kCoordinate, "m");
    if (!(v[2] > 0.0)) c.fail("the radius must be positive, not " + quantityText(v[2], "m"));
    stone.shape = Stone::Shape::circle;
    stone.center = v.head<2>();
    stone.radius = v[2];
    return stone;
  }
  const ConfigNode list = node["polygon"];
  if (!list.isSequence()) list.fail("must be a list of vertices [[x, y], …]");
  if (list.size() < 3) list.fail("a stone needs at least 3 vertices, not " + std::to_string(list.size()));
  for (std::size_t k = 0; k < list.size(); ++k)
    stone.vertices.emplace_back(Eigen::Vector2d(list[k].asVector(2, limits::kCoordinate, "m")));
  if (!isConvexCounterClockwise(stone.vertices)) {
    Polygon reversed(stone.vertices.rbegin(), stone.vertices.rend());
    if (isConvexCounterClockwise(reversed)) list.fail("the vertices run clockwise; list them counter-clockwise");
    list.fail("the polygon is not convex (or repeats a vertex, or has three in a line); split it into convex stones");
  }
  return stone;
}

}  // namespace

StonesTerrain::StonesTerrain(std::vector<Stone> stones, double depth) : stones_(std::move(stones)), depth_(depth) {
  if (stones_.empty()) throw std::invalid_argument("stones terrain: at least one stone is needed");
  if (!(depth > 0.0)) throw std::invalid_argument("stones terrain: the depth must be positive");
  // Buckets about as wide as a typical stone: a point meets a few stones.
  std::vector<double> sizes;
  for (const Stone& stone : stones_) {
    sides_.push_back(stone.shape == Stone::Shape::polygon ? insetSides(stone.vertices) : std::vector<HalfPlane>{});
    extent_.extend(stone.bounds());
    sizes.push_back(stone.bounds().sizes().maxCoeff());
  }
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2), sizes.end());
  bucket_size_ = std::max(0.05, sizes[sizes.size() / 2]);
  const Eigen::Vector2d band = Eigen::Vector2d::Constant(kEdgeSmoothingWidth);
  for (std::size_t k = 0; k < stones_.size(); ++k) {
    const Eigen::AlignedBox2d box = stones_[k].bounds();
    const Eigen::Vector2i lo = bucketOf(box.min() - band), hi = bucketOf(box.max() + band);
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i) buckets_[bucketKey(i, j)].push_back(static_cast<int>(k));
  }
}

std::unique_ptr<Terrain> StonesTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "stones", "depth"});
  const double depth = node.has("depth") ? node["depth"].positive(limits::kCoordinate, "m") : 1.0;
  const ConfigNode list = node["stones"];
  if (!list.isSequence() || list.size() == 0) list.fail("must be a non-empty list of stones");
  std::vector<Stone> stones;
  std::size_t vertices = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    stones.push_back(loadStone(list[k]));
    vertices += stones.back().shape == Stone::Shape::circle ? 1 : stones.back().vertices.size();
    if (vertices > static_cast<std::size_t>(limits::kStoneVertices))
      list[k].fail("the stones have " + std::to_string(vertices) + " vertices so far (a circle counts one); at most " +
                   std::to_string(limits::kStoneVertices));
    if (!(stones.back().height > -depth))
      list[k]["height"].fail("the stone's top lies at or below the ground between the stones (−depth = " +
                             quantityText(-depth, "m") + ")");
  }
  // A foot on two overlapping stones would stand at the sum of their heights.
  const StonesTerrain terrain(stones, depth);
  for (std::size_t k = 0; k < stones.size(); ++k)
    for (int other : terrain.stonesNear(stones[k].bounds()))
      if (static_cast<std::size_t>(other) < k && overlap(stones[k], stones[static_cast<std::size_t>(other)]))
        list[k].fail("overlaps stone " + std::to_string(other) + " (" + list[static_cast<std::size_t>(other)].key() +
                     "); stones may touch but not overlap");
  return std::make_unique<StonesTerrain>(std::move(stones), depth);
}

Eigen::Vector2i StonesTerrain::bucketOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d u = (p / bucket_size_).array().floor();
  return u.cwiseMax(-1e9).cwiseMin(1e9).cast<int>();
}

const std::vector<int>& StonesTerrain::bucket(const Eigen::Vector2i& b) const {
  static const std::vector<int> none;
  const auto found = buckets_.find(bucketKey(b.x(), b.y()));
  return found == buckets_.end() ? none : found->second;
}

StonesTerrain::Jet StonesTerrain::indicator(const Stone& stone, const Eigen::Vector2d& p) const {
  Jet f;
  f.value = 1.0;
  // One factor S(d(p)) with its derivatives by the chain rule, multiplied in
  // by the product rule up to third order.
  const auto multiply = [&f](const EdgeProfile& s, const Eigen::Vector2d& dd, const Eigen::Matrix2d& ddd) {
    Jet g;
    g.value = s.value;
    g.d1 = s.d1 * dd;
    g.d2 = s.d2 * dd * dd.transpose() + s.d1 * ddd;
    for (int i = 0; i < 2; ++i)
      for (int j = i; j < 2; ++j)
        for (int k = j; k < 2; ++k)
          g.d3[third(i, j, k)] = s.d3 * dd[i] * dd[j] * dd[k] +
                                 s.d2 * (ddd(i, j) * dd[k] + ddd(i, k) * dd[j] + ddd(j, k) * dd[i]);
    Jet h;
    h.value = f.value * g.value;
    h.d1 = f.d1 * g.value + f.value * g.d1;
    h.d2 = f.d2 * g.value + f.d1 * g.d1.transpose() + g.d1 * f.d1.transpose() + f.value * g.d2;
    for (int i = 0; i < 2; ++i)
      for (int j = i; j < 2; ++j)
        for (int k = j; k < 2; ++k)
          h.d3[third(i, j, k)] = f.d3[third(i, j, k)] * g.value + f.d2(i, j) * g.d1[k] + f.d2(i, k) * g.d1[j] +
                                 f.d2(j, k) * g.d1[i] + f.d1[i] * g.d2(j, k) + f.d1[j] * g.d2(i, k) +
                                 f.d1[k] * g.d2(i, j) + f.value * g.d3[third(i, j, k)];
    f = h;
  };
  if (stone.shape == Stone::Shape::circle) {
    // d = (r² − |p − c|²)/(2r): the distance to the rim to first order, and a polynomial.
    const Eigen::Vector2d q = p - stone.center;
    const double d = (stone.radius * stone.radius - q.squaredNorm()) / (2.0 * stone.radius);
    const EdgeProfile s = smoothUnitStep(d);
    if (s.value == 1.0 && s.d1 == 0.0) return f;
    multiply(s, -q / stone.radius, -Eigen::Matrix2d::Identity() / stone.radius);
    return f;
  }
  const std::vector<HalfPlane>& sides = sides_[static_cast<std::size_t>(&stone - stones_.data())];
  for (const HalfPlane& side : sides) {
    const EdgeProfile s = smoothUnitStep(side.distance(p));
    if (s.value == 0.0 && s.d1 == 0.0) return Jet{};
    if (s.value == 1.0 && s.d1 == 0.0) continue;
    multiply(s, side.normal, Eigen::Matrix2d::Zero());
  }
  return f;
}

StonesTerrain::Jet StonesTerrain::evaluate(const Eigen::Vector2d& p) const {
  Jet h;
  h.value = -depth_;
  if (!p.allFinite()) return h;
  for (int k : bucket(bucketOf(p))) {
    const Stone& stone = stones_[static_cast<std::size_t>(k)];
    const Jet I = indicator(stone, p);
    if (I.value == 1.0 && I.d1.isZero()) {  // on its flat top, where no other stone's band reaches: exactly its height
      Jet top;
      top.value = stone.height;
      return top;
    }
    const double rise = stone.height + depth_;
    h.value += rise * I.value;
    h.d1 += rise * I.d1;
    h.d2 += rise * I.d2;
    h.d3 += rise * I.d3;
  }
  h.d2(1, 0) = h.d2(0, 1);  // symmetric to the last bit
  return h;
}

double StonesTerrain::height(double x, double y) const { return evaluate({x, y}).value; }
Eigen::Vector2d StonesTerrain::gradient(double x, double y) const { return evaluate({x, y}).d1; }
Eigen::Matrix2d StonesTerrain::hessian(double x, double y) const { return evaluate({x, y}).d2; }
Eigen::Vector4d StonesTerrain::thirdDerivatives(double x, double y) const { return evaluate({x, y}).d3; }

int StonesTerrain::stoneAt(const Eigen::Vector2d& p) const {
  if (!p.allFinite()) return -1;
  for (int k : bucket(bucketOf(p)))
    if (stones_[static_cast<std::size_t>(k)].inside(p) >= 0.0) return k;
  return -1;
}

bool StonesTerrain::footholdAllowed(double x, double y) const {
  const Eigen::Vector2d p(x, y);
  if (!p.allFinite()) return false;
  for (int k : bucket(bucketOf(p)))
    if (stones_[static_cast<std::size_t>(k)].inside(p) >= 0.5 * kEdgeSmoothingWidth) return true;
  return false;
}

std::pair<int, double> StonesTerrain::nearestStone(const Eigen::Vector2d& p) const {
  const auto distance = [&](const Stone& stone) {
    if (stone.inside(p) >= 0.0) return 0.0;
    if (stone.shape == Stone::Shape::circle) return -stone.inside(p);
    return (nearestPoint(stone.vertices, p) - p).norm();
  };
  std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
  const auto consider = [&](int k) {
    const double d = distance(stones_[static_cast<std::size_t>(k)]);
    if (d < best.second) best = {k, d};
  };
  // Ring by ring of buckets around p while that costs less than all stones;
  // a stone in ring r + 1 or beyond is at least r buckets away.
  const double far = std::sqrt(extent_.squaredExteriorDistance(p)) + extent_.sizes().norm();
  const int rings = static_cast<int>(std::ceil(far / bucket_size_)) + 1;
  if (p.allFinite() && static_cast<double>(rings) * rings < static_cast<double>(stones_.size())) {
    const Eigen::Vector2i b = bucketOf(p);
    for (int r = 0; r <= rings && !(best.second <= (r - 1) * bucket_size_); ++r)
      for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i)
          if (std::max(std::abs(i), std::abs(j)) == r)
            for (int k : bucket(b + Eigen::Vector2i(i, j))) consider(k);
    return best;
  }
  for (std::size_t k = 0; k < stones_.size(); ++k) consider(static_cast<int>(k));
  return best;
}

double StonesTerrain::standingHeight(double x, double y) const {
  const int k = nearestStone({x, y}).first;
  return k < 0 ? height(x, y) : stones_[static_cast<std::size_t>(k)].height;
}

std::vector<int> StonesTerrain::stonesNear(const Eigen::AlignedBox2d& box) const {
  std::vector<int> found;
  if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite()) return found;
  const Eigen::Vector2i lo = bucketOf(box.min()), hi = bucketOf(box.max());
  const double buckets = (hi - lo + Eigen::Vector2i::Ones()).cast<double>().prod();
  if (buckets < static_cast<double>(stones_.size())) {
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i)
        for (int k : bucket({i, j})) found.push_back(k);
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
  } else {
    for (std::size_t k = 0; k < stones_.size(); ++k) found.push_back(static_cast<int>(k));
  }
  found.erase(std::remove_if(found.begin(), found.end(),
                             [&](int k) { return !stones_[static_cast<std::size_t>(k)].bounds().intersects(box); }),
              found.end());
  return found;
}

}  // namespace kleg
