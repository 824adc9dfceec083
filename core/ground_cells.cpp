#include "kleg/core/ground_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kleg/core/rotation.h"

namespace kleg {

GroundCells::GroundCells(const Terrain& terrain, const std::vector<NoGoRegion>& no_go, const GroundBox& area) {
  columns_ = std::max(1, static_cast<int>(std::ceil((area.upper.x() - area.lower.x()) / kCellSize)));
  rows_ = std::max(1, static_cast<int>(std::ceil((area.upper.y() - area.lower.y()) / kCellSize)));
  area_.lower = area.lower;
  area_.upper = area.lower + kCellSize * Eigen::Vector2d(columns_, rows_);

  // Heights and foothold permission at the corners, shared by neighbouring cells.
  const int corner_columns = columns_ + 1;
  std::vector<double> corner_height(static_cast<std::size_t>(corner_columns * (rows_ + 1)));
  std::vector<char> corner_allowed(corner_height.size());
  for (int r = 0; r <= rows_; ++r) {
    for (int c = 0; c <= columns_; ++c) {
      const double x = area_.lower.x() + c * kCellSize, y = area_.lower.y() + r * kCellSize;
      const std::size_t k = static_cast<std::size_t>(r * corner_columns + c);
      corner_height[k] = terrain.height(x, y);
      corner_allowed[k] = terrain.footholdAllowed(x, y);
    }
  }

  // Over a cell of slope g the corners differ by at most |g|·√2·kCellSize.
  const double max_corner_rise = kMaxFootholdSlope * std::sqrt(2.0) * kCellSize;
  cells_.resize(static_cast<std::size_t>(columns_ * rows_));
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < columns_; ++c) {
      Cell& cell = cells_[static_cast<std::size_t>(r * columns_ + c)];
      const Eigen::Vector2d p = center({c, r});
      cell.height = terrain.height(p.x(), p.y());
      cell.no_go_distance = std::numeric_limits<double>::infinity();
      for (const NoGoRegion& region : no_go)
        cell.no_go_distance = std::min(cell.no_go_distance, region.distance(p.x(), p.y()));

      double low = cell.height, high = cell.height;
      bool allowed = terrain.footholdAllowed(p.x(), p.y());
      for (int dr = 0; dr <= 1; ++dr) {
        for (int dc = 0; dc <= 1; ++dc) {
          const std::size_t k = static_cast<std::size_t>((r + dr) * corner_columns + c + dc);
          low = std::min(low, corner_height[k]);
          high = std::max(high, corner_height[k]);
          allowed = allowed && corner_allowed[k];
        }
      }
      cell.foothold = allowed && high - low <= max_corner_rise &&
                      terrain.gradient(p.x(), p.y()).norm() <= kMaxFootholdSlope &&
                      cell.no_go_distance >= kFootClearance;
      if (!cell.foothold) ++refused_;
    }
  }
}

Eigen::Vector2i GroundCells::cellAt(const Eigen::Vector2d& p) const {
  const int c = static_cast<int>(std::floor((p.x() - area_.lower.x()) / kCellSize));
  const int r = static_cast<int>(std::floor((p.y() - area_.lower.y()) / kCellSize));
  return {std::clamp(c, 0, columns_ - 1), std::clamp(r, 0, rows_ - 1)};
}

Eigen::Vector2d GroundCells::center(const Eigen::Vector2i& cell) const {
  return area_.lower + kCellSize * (cell.cast<double>() + Eigen::Vector2d::Constant(0.5));
}

std::optional<Eigen::Vector2d> GroundCells::nearestFoothold(const Eigen::Vector2d& target,
                                                            const Eigen::Vector2d& box_center, double yaw,
                                                            const Eigen::Vector2d& half_range) const {
  if (area_.contains(target) && footholdAllowed(cellAt(target))) return target;
  const Eigen::Matrix2d R = yawRotation(yaw).topLeftCorner<2, 2>();
  // The world-axis bounds of the rotated box, then the body-frame test per cell.
  const Eigen::Vector2d reach = R.cwiseAbs() * half_range;
  const Eigen::Vector2i first = cellAt(box_center - reach), last = cellAt(box_center + reach);
  std::optional<Eigen::Vector2d> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int r = first.y(); r <= last.y(); ++r) {
    for (int c = first.x(); c <= last.x(); ++c) {
      if (!footholdAllowed({c, r})) continue;
      const Eigen::Vector2d p = center({c, r});
      const Eigen::Vector2d local = R.transpose() * (p - box_center);
      if ((local.cwiseAbs().array() > half_range.array()).any()) continue;
      const double d = (p - target).squaredNorm();
      if (d < best_distance) best_distance = d, best = p;
    }
  }
  return best;
}

bool GroundCells::rangeAllowed(int x0, int x1, int y0, int y1) const {
  if (x0 < 0 || y0 < 0 || x1 >= columns_ || y1 >= rows_) return false;
  for (int r = y0; r <= y1; ++r)
    for (int c = x0; c <= x1; ++c)
      if (!footholdAllowed({c, r})) return false;
  return true;
}

GroundBox GroundCells::footholdBox(const Eigen::Vector2d& p, const Eigen::Vector2d& max_half) const {
  const Eigen::Vector2i start = cellAt(p);
  int x0 = start.x(), x1 = start.x(), y0 = start.y(), y1 = start.y();
  const auto lowerEdge = [&](int cell, int axis) { return area_.lower[axis] + cell * kCellSize; };
  const auto upperEdge = [&](int cell, int axis) { return area_.lower[axis] + (cell + 1) * kCellSize; };
  // Grow one side at a time, in turn, while the new row or column is all
  // foothold cells and stays within max_half of p.
  for (bool grown = true; grown;) {
    grown = false;
    if (upperEdge(x1 + 1, 0) <= p.x() + max_half.x() && rangeAllowed(x1 + 1, x1 + 1, y0, y1)) ++x1, grown = true;
    if (lowerEdge(x0 - 1, 0) >= p.x() - max_half.x() && rangeAllowed(x0 - 1, x0 - 1, y0, y1)) --x0, grown = true;
    if (upperEdge(y1 + 1, 1) <= p.y() + max_half.y() && rangeAllowed(x0, x1, y1 + 1, y1 + 1)) ++y1, grown = true;
    if (lowerEdge(y0 - 1, 1) >= p.y() - max_half.y() && rangeAllowed(x0, x1, y0 - 1, y0 - 1)) --y0, grown = true;
  }
  GroundBox box{{lowerEdge(x0, 0), lowerEdge(y0, 1)}, {upperEdge(x1, 0), upperEdge(y1, 1)}};
  // p may sit on the border of its cell; keep it inside the closed box.
  box.lower = box.lower.cwiseMin(p);
  box.upper = box.upper.cwiseMax(p);
  return box;
}

}  // namespace kleg
