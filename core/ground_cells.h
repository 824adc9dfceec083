#pragma once
/// The ground around the task cut into square cells and classified once, so
/// that the terrain pass asks a table instead of the terrain at every check:
/// the height at each cell, its distance to the nearest no-go region, and
/// whether a foot may stand anywhere in it (not over a gap, not too steep, not
/// too close to a no-go region).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kleg/core/no_go_region.h"
#include "kleg/core/terrain.h"

namespace kleg {

/// Side of a cell [m]. Small against a foot's reach (≈ 0.1 m) and large against
/// the smoothing band of a terrain edge (kEdgeSmoothingWidth = 5 mm), so that an
/// edge always falls between two corners of a cell and shows as a steep cell.
constexpr double kCellSize = 0.025;
/// Steepest ground a foot may stand on, |∇h| [m/m] (≈ 27°). The friction
/// pyramid is written in the surface frame, so the NLP could use steeper
/// ground, but a foot placed on the flank of an edge would stand on the few
/// millimetres over which the edge is smoothed.
constexpr double kMaxFootholdSlope = 0.5;
/// Least distance from the centre of a foothold cell to any no-go region [m].
/// Larger than the half diagonal of a cell (kCellSize/√2 ≈ 0.018 m), so every
/// point of a foothold cell stays outside the regions (the distance is
/// 1-Lipschitz).
constexpr double kFootClearance = 0.03;

/// An axis-aligned box in the ground plane [m].
struct GroundBox {
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();

  bool contains(const Eigen::Vector2d& p) const {
    return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
  }
};

class GroundCells {
 public:
  /// Classifies the cells covering `area` (grown to whole cells).
  GroundCells(const Terrain& terrain, const std::vector<NoGoRegion>& no_go, const GroundBox& area);

  const GroundBox& area() const { return area_; }
  int columns() const { return columns_; }  ///< along x
  int rows() const { return rows_; }        ///< along y

  /// The cell holding (x, y), clamped onto the grid.
  Eigen::Vector2i cellAt(const Eigen::Vector2d& p) const;
  Eigen::Vector2d center(const Eigen::Vector2i& cell) const;

  /// Terrain height at the centre of the cell [m].
  double height(const Eigen::Vector2i& cell) const { return at(cell).height; }
  /// Signed distance from the centre of the cell to the nearest no-go region
  /// [m], +∞ without regions.
  double noGoDistance(const Eigen::Vector2i& cell) const { return at(cell).no_go_distance; }
  /// A foot may stand anywhere in the cell: the terrain allows a foothold at
  /// its centre and four corners, the slope |∇h| at the centre and the height
  /// differences between the corners are under kMaxFootholdSlope, and the
  /// centre is kFootClearance away from every no-go region.
  bool footholdAllowed(const Eigen::Vector2i& cell) const { return at(cell).foothold; }
  /// Whether some cell of the area is not a foothold cell (there is ground to
  /// keep the feet out of).
  bool anyFootholdRefused() const { return refused_ > 0; }

  /// The foothold nearest to `target` among the cells whose centres lie in the
  /// box `center` ± R(yaw)·half_range (a leg's reach, in the body frame): the
  /// target itself when its own cell is a foothold cell, else the nearest
  /// centre of a foothold cell; nothing when the box holds none.
  std::optional<Eigen::Vector2d> nearestFoothold(const Eigen::Vector2d& target, const Eigen::Vector2d& center,
                                                 double yaw, const Eigen::Vector2d& half_range) const;

  /// The largest box of foothold cells grown from the cell of `p` one row or
  /// column at a time, each side at most `max_half` from p: a convex region
  /// that holds p and no refused cell.
  GroundBox footholdBox(const Eigen::Vector2d& p, const Eigen::Vector2d& max_half) const;

 private:
  struct Cell {
    double height = 0.0;
    double no_go_distance = 0.0;
    bool foothold = false;
  };
  const Cell& at(const Eigen::Vector2i& c) const {
    return cells_[static_cast<std::size_t>(c.y() * columns_ + c.x())];
  }
  bool rangeAllowed(int x0, int x1, int y0, int y1) const;

  GroundBox area_;
  int columns_ = 0;
  int rows_ = 0;
  int refused_ = 0;
  std::vector<Cell> cells_;  ///< row-major: cells_[row * columns_ + column]
};

}  // namespace kleg
