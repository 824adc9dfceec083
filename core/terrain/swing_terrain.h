#pragma once
/// The swing terrain h̄ of one air run (docs/model.md): the highest ground
/// within a disc of radius r around (x, y), smoothed, with exact first and
/// second derivatives for the clearance rows of a swing foot.
///
/// Construction (docs/model.md, "The swing terrain"):
/// 1. the terrain is sampled on a square grid of spacing δ (5 mm, wider only
///    for a region or a disc too large for kSwingTerrainNodes or
///    kSwingTerrainReach); where a foot may not stand (a gap), a sample takes
///    at least the height of the gap's edges, interpolated along the grid's
///    rows and columns between them;
/// 2. each coefficient node takes the largest sample within R = r + 3√2 δ;
/// 3. h̄ is the uniform bicubic B-spline over those coefficients: C², a
///    convex combination of the 16 coefficients around (x, y), smoothing over
///    its support of 4δ (2 cm).
/// The B-spline reads nodes within 2√2 δ of (x, y), and every point of the
/// disc lies in a grid cell whose corners are within √2 δ of it, so h̄(x, y)
/// is at least the highest corner of every cell the disc touches: at least
/// the terrain on the disc wherever the terrain is no higher inside a cell
/// than at its corners (steps, stairs, slopes; an edge is smoothed over 5 mm).
/// Beyond the region the coefficients at its border continue unchanged.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// Spacing of the grid of h̄ [m]; its cubic B-spline smooths over 4 of them (2 cm).
constexpr double kSwingTerrainSpacing = 0.005;
/// At most this many terrain samples per swing terrain, and a disc of at
/// most this many spacings in radius: a larger region or disc gets a wider
/// spacing (and smooths wider), so memory and time stay bounded.
constexpr int kSwingTerrainNodes = 1 << 16;
constexpr int kSwingTerrainReach = 32;

/// The disc radius of h̄: foot_radius plus half the largest knot-to-knot
/// step of the swing [m].
double swingDiscRadius(double foot_radius, double largest_step);

class SwingTerrain {
 public:
  /// h̄ over `region` (the area the swing's knots may reach, in x and y) for
  /// discs of `radius` r ≥ 0 [m]. A non-finite or empty region or a
  /// negative radius is std::invalid_argument.
  SwingTerrain(const Terrain& terrain, double radius, const Eigen::AlignedBox2d& region);

  double height(double x, double y) const;             ///< h̄ [m]
  Eigen::Vector2d gradient(double x, double y) const;  ///< (h̄_x, h̄_y)
  Eigen::Matrix2d hessian(double x, double y) const;   ///< [[h̄_xx, h̄_xy], [h̄_xy, h̄_yy]]

  double radius() const { return radius_; }    ///< r [m]
  double spacing() const { return spacing_; }  ///< δ [m]

 private:
  /// h̄ and its derivatives up to `order` (0, 1 or 2) at (x, y): value,
  /// (∂x, ∂y), (∂xx, ∂xy, ∂yy).
  struct Evaluation {
    double value = 0.0;
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
    Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
  };
  Evaluation evaluate(double x, double y, int order) const;
  double coefficient(int i, int j) const;  ///< clamped to the grid

  double radius_;
  double spacing_;
  Eigen::Vector2d origin_;  ///< node (0, 0) [m]
  int columns_ = 0, rows_ = 0;  ///< nodes along x, along y
  std::vector<double> coefficients_;  ///< row-major, rows_ × columns_
};

}  // namespace kleg
