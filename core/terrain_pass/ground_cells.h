#pragma once
/// The ground around the task cut into square cells and classified once, so
/// that the terrain pass asks a table instead of the terrain at every check:
/// the height at each cell, its distance to the nearest no-go region, and
/// whether a foot may stand anywhere in it (not over a gap, not too steep, not
/// too close to a no-go region). The cells are world-axis squares, but only
/// those meeting an oriented box are kept: a band along the walk, whatever
/// its direction.

#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/terrain/ground_box.h"
#include "kleg/core/terrain/no_go_region.h"
#include "kleg/core/terrain_pass/oriented_box.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

struct Scenario;

/// Side of a cell [m]. Small against a foot's reach (≈ 0.1 m) and large against
/// the smoothing band of a terrain edge (kEdgeSmoothingWidth = 5 mm), so that an
/// edge always falls between two corners of a cell and shows as a steep cell.
constexpr double kCellSize = 0.025;

/// Where a foot may stand (planner.max_foothold_slope, planner.foot_clearance).
struct FootholdLimits {
  /// Steepest ground, |∇h| [m/m]. The friction pyramid is written in the
  /// surface frame, so the NLP could use steeper ground, but a foot placed on
  /// the flank of an edge would stand on the few millimetres over which the
  /// edge is smoothed.
  double max_slope = 0.0;
  /// Whether μ sets max_slope, below planner.max_foothold_slope: a foot on
  /// ground of slope s (tan of its angle) slides unless μ ≥ s.
  bool slope_from_friction = false;
  /// Least distance from the centre of a foothold cell to any no-go region
  /// [m]. At least the half diagonal of a cell (kCellSize/√2 ≈ 0.018 m), so
  /// every point of a foothold cell stays outside the regions (the distance
  /// is 1-Lipschitz).
  double clearance = 0.0;

  /// What a foot may not stand on, with the keys that set it: "a gap, ground
  /// steeper than planner.max_foothold_slope 0.5, or within …".
  std::string describe() const;
};

/// The scenario's limits: the slope min(planner.max_foothold_slope, μ).
/// InputError when planner.foot_clearance is under the half diagonal of a
/// cell.
FootholdLimits footholdLimits(const Scenario& scenario);

class GroundCells {
 public:
  /// Lays the cells over the world-axis bounding box of `region` and
  /// classifies those that meet it; the others are refused, at height 0.
  GroundCells(const Terrain& terrain, const std::vector<NoGoRegion>& no_go, const OrientedBox& region,
              const FootholdLimits& limits);

  /// How many cells the constructor would classify for `region`, cheaply and
  /// before any is built: +∞ for a grid over 10⁶ cells wide or tall, or a
  /// region with a corner that is not finite.
  static double countFor(const OrientedBox& region);

  const GroundBox& area() const { return area_; }
  const FootholdLimits& limits() const { return limits_; }
  int columns() const { return columns_; }  ///< along x
  int rows() const { return rows_; }        ///< along y

  /// The cell holding (x, y), clamped onto the grid.
  Eigen::Vector2i cellAt(const Eigen::Vector2d& p) const;
  Eigen::Vector2d center(const Eigen::Vector2i& cell) const;

  /// The ground the robot stands on at the centre of the cell, Terrain::standingHeight [m].
  double height(const Eigen::Vector2i& cell) const { return at(cell).height; }
  /// A foot may stand anywhere in the cell: the terrain allows a foothold at
  /// its centre and four corners, the slope |∇h| at the centre and the height
  /// differences between the corners are under limits().max_slope, and the
  /// centre is limits().clearance away from every no-go region.
  bool footholdAllowed(const Eigen::Vector2i& cell) const { return at(cell).foothold; }
  /// Whether the cell meets the region given to the constructor.
  bool classified(const Eigen::Vector2i& cell) const {
    const Span& span = spans_[static_cast<std::size_t>(cell.y())];
    return cell.x() >= span.first && cell.x() <= span.last;
  }
  /// Whether some classified cell is not a foothold cell (there is ground to
  /// keep the feet out of).
  bool anyFootholdRefused() const { return refused_ > 0; }

  /// The foothold nearest to `target` among the cells whose centres lie in the
  /// box `center` ± R(yaw)·half_range (a leg's reach, in the body frame): the
  /// target itself when its own cell is a foothold cell, else the nearest
  /// centre of a foothold cell; nothing when the box holds none.
  std::optional<Eigen::Vector2d> nearestFoothold(const Eigen::Vector2d& target, const Eigen::Vector2d& center,
                                                 double yaw, const Eigen::Vector2d& half_range) const;
  /// The cells whose centres lie in that box, row by row.
  std::vector<Eigen::Vector2i> cellsWithin(const Eigen::Vector2d& center, double yaw,
                                           const Eigen::Vector2d& half_range) const;
  /// Why none of `cells` is a foothold cell, naming each limit that refuses
  /// some of them with how many and the value nearest the limit: "of its 96
  /// cells, 96 are steeper than planner.max_foothold_slope 0.15 (the gentlest
  /// 0.2)". Refused cells that meet no limit lie outside the classified area.
  std::string whyRefused(const std::vector<Eigen::Vector2i>& cells) const;

  /// The largest box of foothold cells grown from the cell of `p` one row or
  /// column at a time, each side at most `max_half` from p: a convex region
  /// that holds p and no refused cell.
  GroundBox footholdBox(const Eigen::Vector2d& p, const Eigen::Vector2d& max_half) const;

 private:
  struct Cell {
    double height = 0.0;
    double no_go_distance = 0.0;
    float steepness = 0.0f;  ///< max(|∇h| at the centre, corner rise / (√2 kCellSize)) [m/m]
    bool over_gap = false;   ///< the terrain refuses a foothold at the centre or a corner
    bool foothold = false;
  };
  /// The classified columns first..last of a row (first > last: none), and
  /// where the row's cells start in cells_.
  struct Span {
    int first = 0;
    int last = -1;
    std::size_t offset = 0;
    int size() const { return std::max(0, last - first + 1); }
  };
  struct Grid {
    GroundBox area;
    int columns = 0;
    int rows = 0;
    std::vector<Span> spans;
  };
  /// The grid for `region`, or nothing when it is over 10⁶ cells wide or tall
  /// or a corner is not finite.
  static std::optional<Grid> layOut(const OrientedBox& region);

  const Cell& at(const Eigen::Vector2i& c) const {
    static const Cell outside;
    const Span& span = spans_[static_cast<std::size_t>(c.y())];
    if (c.x() < span.first || c.x() > span.last) return outside;
    return cells_[span.offset + static_cast<std::size_t>(c.x() - span.first)];
  }
  bool rangeAllowed(int x0, int x1, int y0, int y1) const;

  GroundBox area_;
  FootholdLimits limits_;
  int columns_ = 0;
  int rows_ = 0;
  int refused_ = 0;
  std::vector<Span> spans_;  ///< one per row
  std::vector<Cell> cells_;  ///< row by row, each row's classified columns
};

}  // namespace kleg
