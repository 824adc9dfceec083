#include "kleg/core/terrain_pass/ground_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "kleg/core/model/rotation.h"
#include "kleg/core/input/error.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/pass_text.h"

namespace kleg {

namespace {

/// Grids wider or taller than this many cells are refused (a row span each
/// would already take 16 MB); every row of the grid meets the region, so such
/// a grid would also hold at least as many classified cells.
constexpr double kMaxGridSide = 1e6;

/// The x-range of a convex polygon within the strip y0 ≤ y ≤ y1: its vertices
/// inside the strip and its edges' crossings of the two lines. Empty
/// (lower > upper) when the polygon misses the strip.
Eigen::Vector2d stripRange(const std::array<Eigen::Vector2d, 4>& polygon, double y0, double y1) {
  Eigen::Vector2d range(std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity());
  const auto take = [&range](double x) { range = {std::min(range[0], x), std::max(range[1], x)}; };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    if (a.y() >= y0 && a.y() <= y1) take(a.x());
    for (const double y : {y0, y1})
      if ((a.y() - y) * (b.y() - y) < 0.0) take(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
  }
  return range;
}

}  // namespace

std::optional<GroundCells::Grid> GroundCells::layOut(const OrientedBox& region) {
  const auto corners = region.corners();
  for (const Eigen::Vector2d& p : corners)
    if (!p.allFinite()) return std::nullopt;
  Grid grid;
  grid.area = region.bounds();
  const Eigen::Vector2d sides = ((grid.area.upper - grid.area.lower) / kCellSize).array().ceil();
  if (!sides.allFinite() || sides.maxCoeff() > kMaxGridSide) return std::nullopt;  // beyond 1e300 m, say
  grid.columns = std::max(1, static_cast<int>(sides.x()));
  grid.rows = std::max(1, static_cast<int>(sides.y()));
  grid.area.upper = grid.area.lower + kCellSize * Eigen::Vector2d(grid.columns, grid.rows);
  grid.spans.resize(static_cast<std::size_t>(grid.rows));
  for (int r = 0; r < grid.rows; ++r) {
    const double y0 = grid.area.lower.y() + r * kCellSize;
    const Eigen::Vector2d range = stripRange(corners, y0, y0 + kCellSize);
    if (!(range[0] <= range[1])) continue;
    Span& span = grid.spans[static_cast<std::size_t>(r)];
    const auto column = [&](double x) {
      return std::clamp(static_cast<int>(std::floor((x - grid.area.lower.x()) / kCellSize)), 0, grid.columns - 1);
    };
    span.first = column(range[0]);
    span.last = column(range[1]);
  }
  return grid;
}

double GroundCells::countFor(const OrientedBox& region) {
  const std::optional<Grid> grid = layOut(region);
  if (!grid) return std::numeric_limits<double>::infinity();
  double count = 0.0;
  for (const Span& span : grid->spans) count += span.size();
  return count;
}

std::string FootholdLimits::describe() const {
  std::string steep = "ground steeper than planner.max_foothold_slope " + shortNumber(max_slope);
  if (slope_from_friction)
    steep = "ground steeper than environment.friction " + shortNumber(max_slope) + " allows (a foot on slope s needs μ ≥ s)";
  return "a gap, " + steep + ", or within planner.foot_clearance " + shortNumber(clearance) + " m of a no-go region";
}

FootholdLimits footholdLimits(const Scenario& scenario) {
  const PlannerSettings& settings = scenario.planner;
  const double half_diagonal = kCellSize / std::sqrt(2.0);
  if (!(settings.foot_clearance >= half_diagonal))
    throw InputError(scenario.where("planner.foot_clearance"), "planner.foot_clearance",
                     "must be at least " + shortNumber(half_diagonal) + " m, half the diagonal of a " +
                         shortNumber(kCellSize) + " m ground cell, so that no point of a foothold cell is in a region");
  const double friction = scenario.environment.friction;
  return {std::min(settings.max_foothold_slope, friction), friction < settings.max_foothold_slope,
          settings.foot_clearance};
}

GroundCells::GroundCells(const Terrain& terrain, const std::vector<NoGoRegion>& no_go, const OrientedBox& region,
                         const FootholdLimits& limits)
    : limits_(limits) {
  std::optional<Grid> grid = layOut(region);
  if (!grid) throw std::length_error("ground cells: the area is too large for a grid");
  area_ = grid->area;
  columns_ = grid->columns;
  rows_ = grid->rows;
  spans_ = std::move(grid->spans);
  std::size_t count = 0;
  for (Span& span : spans_) {
    span.offset = count;
    count += static_cast<std::size_t>(span.size());
  }
  cells_.resize(count);

  // Heights and foothold permission at the corners of a row's cells: the
  // corner line below the row and the one above, each shared with the
  // neighbouring row.
  struct CornerLine {
    int first = 0;
    std::vector<double> height;
    std::vector<char> allowed;
  };
  const auto cornerLine = [&](int line, int first, int last) {
    CornerLine corners;
    corners.first = first;
    for (int c = first; c <= last + 1; ++c) {
      const double x = area_.lower.x() + c * kCellSize, y = area_.lower.y() + line * kCellSize;
      corners.height.push_back(terrain.height(x, y));
      corners.allowed.push_back(terrain.footholdAllowed(x, y));
    }
    return corners;
  };
  // Corner line j serves rows j − 1 and j: it spans both rows' columns.
  const auto lineRange = [&](int line) {
    int first = columns_, last = -1;
    for (int r = line - 1; r <= line; ++r) {
      if (r < 0 || r >= rows_) continue;
      const Span& span = spans_[static_cast<std::size_t>(r)];
      if (span.size() == 0) continue;
      first = std::min(first, span.first);
      last = std::max(last, span.last);
    }
    return std::make_pair(first, last);
  };

  // Over a cell of slope g the corners differ by at most |g|·√2·kCellSize.
  const double max_corner_rise = limits_.max_slope * std::sqrt(2.0) * kCellSize;
  auto [first0, last0] = lineRange(0);
  CornerLine below = cornerLine(0, first0, last0);
  for (int r = 0; r < rows_; ++r) {
    const auto [first1, last1] = lineRange(r + 1);
    CornerLine above = cornerLine(r + 1, first1, last1);
    const Span& span = spans_[static_cast<std::size_t>(r)];
    for (int c = span.first; c <= span.last; ++c) {
      Cell& cell = cells_[span.offset + static_cast<std::size_t>(c - span.first)];
      const Eigen::Vector2d p = center({c, r});
      const double h = terrain.height(p.x(), p.y());
      cell.height = terrain.standingHeight(p.x(), p.y());  // the body's reference reads this
      cell.no_go_distance = std::numeric_limits<double>::infinity();
      for (const NoGoRegion& nogo : no_go)
        cell.no_go_distance = std::min(cell.no_go_distance, nogo.distance(p.x(), p.y()));

      double low = h, high = h;
      bool allowed = terrain.footholdAllowed(p.x(), p.y());
      for (const CornerLine* line : {&below, &above}) {
        for (int dc = 0; dc <= 1; ++dc) {
          const std::size_t k = static_cast<std::size_t>(c + dc - line->first);
          low = std::min(low, line->height[k]);
          high = std::max(high, line->height[k]);
          allowed = allowed && line->allowed[k];
        }
      }
      const double gradient = terrain.gradient(p.x(), p.y()).norm();
      cell.foothold = allowed && high - low <= max_corner_rise && gradient <= limits_.max_slope &&
                      cell.no_go_distance >= limits_.clearance;
      cell.over_gap = !allowed;
      cell.steepness = static_cast<float>(std::max(gradient, (high - low) / (std::sqrt(2.0) * kCellSize)));
      if (!cell.foothold) ++refused_;
    }
    below = std::move(above);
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

std::vector<Eigen::Vector2i> GroundCells::cellsWithin(const Eigen::Vector2d& box_center, double yaw,
                                                      const Eigen::Vector2d& half_range) const {
  const Eigen::Matrix2d R = yawRotation(yaw).topLeftCorner<2, 2>();
  // The world-axis bounds of the rotated box, then the body-frame test per cell.
  const Eigen::Vector2d reach = R.cwiseAbs() * half_range;
  const Eigen::Vector2i first = cellAt(box_center - reach), last = cellAt(box_center + reach);
  std::vector<Eigen::Vector2i> cells;
  for (int r = first.y(); r <= last.y(); ++r) {
    for (int c = first.x(); c <= last.x(); ++c) {
      const Eigen::Vector2d local = R.transpose() * (center({c, r}) - box_center);
      if ((local.cwiseAbs().array() <= half_range.array()).all()) cells.emplace_back(c, r);
    }
  }
  return cells;
}

std::optional<Eigen::Vector2d> GroundCells::nearestFoothold(const Eigen::Vector2d& target,
                                                            const Eigen::Vector2d& box_center, double yaw,
                                                            const Eigen::Vector2d& half_range) const {
  if (area_.contains(target) && footholdAllowed(cellAt(target))) return target;
  std::optional<Eigen::Vector2d> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2i& cell : cellsWithin(box_center, yaw, half_range)) {
    if (!footholdAllowed(cell)) continue;
    const Eigen::Vector2d p = center(cell);
    const double d = (p - target).squaredNorm();
    if (d < best_distance) best_distance = d, best = p;
  }
  return best;
}

std::string GroundCells::whyRefused(const std::vector<Eigen::Vector2i>& cells) const {
  int gap = 0, steep = 0, near = 0, outside = 0;
  double gentlest = std::numeric_limits<double>::infinity(), farthest = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2i& c : cells) {
    const Cell& cell = at(c);
    if (cell.foothold) continue;
    bool named = false;
    if (cell.over_gap) ++gap, named = true;
    if (cell.steepness > limits_.max_slope) {
      ++steep, named = true;
      gentlest = std::min(gentlest, static_cast<double>(cell.steepness));
    }
    if (cell.no_go_distance < limits_.clearance) {
      ++near, named = true;
      farthest = std::max(farthest, cell.no_go_distance);
    }
    if (!named) ++outside;
  }
  std::vector<std::string> reasons;
  if (gap > 0) reasons.push_back(std::to_string(gap) + " lie over a gap");
  if (steep > 0) {
    const std::string value = numberBeside(gentlest, limits_.max_slope);
    reasons.push_back(std::to_string(steep) + " are steeper than " +
                      (limits_.slope_from_friction
                           ? "environment.friction " + shortNumber(limits_.max_slope) +
                                 " allows (a foot on slope s needs μ ≥ s; the gentlest " + value + ")"
                           : "planner.max_foothold_slope " + shortNumber(limits_.max_slope) + " (the gentlest " +
                                 value + ")"));
  }
  if (near > 0)
    reasons.push_back(std::to_string(near) + " are within planner.foot_clearance " + shortNumber(limits_.clearance) +
                      " m of a no-go region (" +
                      (farthest > 0.0 ? "the farthest " + numberBeside(farthest, limits_.clearance) + " m"
                                      : "each inside one") + ")");
  if (outside > 0) reasons.push_back(std::to_string(outside) + " lie outside the ground the terrain pass classified");
  if (reasons.empty()) return "its range holds no ground cell: it may not stand on " + limits_.describe();
  std::string text = "of its " + std::to_string(cells.size()) + " cells, ";
  for (std::size_t k = 0; k < reasons.size(); ++k)
    text += (k == 0 ? "" : k + 1 == reasons.size() ? " and " : ", ") + reasons[k];
  return text;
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
