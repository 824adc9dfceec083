#pragma once
/// Ground from a grid of measured or drawn heights (a CSV or PGM file, see
/// height_grid_file.h), interpolated by the tensor-product cubic spline
/// through the samples with natural ends (zero second derivative across
/// the border). It reproduces every sample, is C² everywhere inside the grid
/// and a cubic polynomial in x and in y on each cell, so its third
/// derivatives are exact per cell (and jump across cell borders). Outside
/// the grid the query point is clamped onto the border: the height there is
/// that of the nearest border point and the derivatives across the border are 0.

#include <memory>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// Heights on a regular grid: sample (row r, column c) is at
/// (origin.x + c·resolution, origin.y + r·resolution).
struct HeightGrid {
  int rows = 0;
  int cols = 0;
  double resolution = 0.0;                           ///< sample spacing [m]
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< position of sample (0, 0) [m]
  std::vector<double> heights;                       ///< [m], row-major: heights[r * cols + c]

  double at(int row, int col) const { return heights[static_cast<std::size_t>(row * cols + col)]; }
};

class HeightmapTerrain : public Terrain {
 public:
  /// Needs at least 2×2 finite heights and resolution > 0; otherwise
  /// std::invalid_argument.
  explicit HeightmapTerrain(HeightGrid grid);

  /// {type: heightmap, file, resolution, origin ([0, 0]), scale}. The file is
  /// relative to the scenario file unless absolute. Heights are the file's
  /// values times scale: for CSV scale is optional (1, the values being in m),
  /// for PGM it is required (m per grey level). File row 0 is at y = origin.y.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);
  /// The file such a node names, as fromConfig reads it.
  static std::string filePath(const ConfigNode& node);

  std::string type() const override { return "heightmap"; }
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  Eigen::Matrix2d hessian(double x, double y) const override;
  Eigen::Vector4d thirdDerivatives(double x, double y) const override;

 private:
  /// Where a point falls: cell (row, col), local coordinates in [0, 1], and
  /// whether it was clamped in x or y.
  struct Cell {
    int row = 0;
    int col = 0;
    double s = 0.0;  ///< along y
    double t = 0.0;  ///< along x
    bool clamped_x = false;
    bool clamped_y = false;
    bool finite = true;  ///< false for a NaN or infinite point
  };

  Cell locate(double x, double y) const;
  /// ∂^(mx+my) h / ∂x^mx ∂y^my on the cell (mx, my ≤ 3).
  double partial(const Cell& cell, int mx, int my) const;
  double coefficient(int row, int col) const;  ///< row in −1..rows, col in −1..cols

  HeightGrid grid_;
  std::vector<double> coefficients_;  ///< B-spline coefficients, (rows + 2) × (cols + 2), row-major
};

}  // namespace kleg
