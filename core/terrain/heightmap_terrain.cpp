#include "kleg/core/terrain/heightmap_terrain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kleg/core/input/limits.h"
#include "kleg/core/terrain/height_grid_file.h"

namespace kleg {
namespace {

/// The B-spline coefficients c_−1 … c_n of the natural cubic spline through
/// z_0 … z_{n−1} on unit spacing. Interpolation at knot i reads
/// (c_{i−1} + 4c_i + c_{i+1})/6 = z_i, and a natural end c_−1 − 2c_0 + c_1 = 0;
/// together they give c_0 = z_0 and c_{n−1} = z_{n−1}, a tridiagonal,
/// diagonally dominant system for the interior (solved by the Thomas
/// algorithm), and the end coefficients by reflection c_−1 = 2c_0 − c_1.
std::vector<double> splineCoefficients(const std::vector<double>& z) {
  const int n = static_cast<int>(z.size());
  std::vector<double> c(static_cast<std::size_t>(n + 2));  // c[k + 1] holds c_k
  c[1] = z[0];
  c[n] = z[n - 1];
  const int interior = n - 2;
  if (interior > 0) {
    std::vector<double> upper(static_cast<std::size_t>(interior));
    std::vector<double> rhs(static_cast<std::size_t>(interior));
    for (int k = 0; k < interior; ++k) {
      const int i = k + 1;
      double d = 6.0 * z[i];
      if (i == 1) d -= z[0];
      if (i == n - 2) d -= z[n - 1];
      const double pivot = 4.0 - (k > 0 ? upper[k - 1] : 0.0);
      upper[k] = 1.0 / pivot;
      rhs[k] = (d - (k > 0 ? rhs[k - 1] : 0.0)) / pivot;
    }
    for (int k = interior - 1; k >= 0; --k) c[k + 2] = rhs[k] - (k + 1 < interior ? upper[k] * c[k + 3] : 0.0);
  }
  c[0] = 2.0 * c[1] - c[2];
  c[n + 1] = 2.0 * c[n] - c[n - 1];
  return c;
}

/// The four uniform cubic B-spline weights of a cell at t ∈ [0, 1], for
/// coefficients i − 1 … i + 2, differentiated `order` times in t.
std::array<double, 4> basis(double t, int order) {
  const double r = 1.0 - t;
  switch (order) {
    case 0:
      return {r * r * r / 6.0, (4.0 + t * t * (3.0 * t - 6.0)) / 6.0, (1.0 + t * (3.0 + t * (3.0 - 3.0 * t))) / 6.0,
              t * t * t / 6.0};
    case 1:
      return {-0.5 * r * r, t * (1.5 * t - 2.0), 0.5 + t * (1.0 - 1.5 * t), 0.5 * t * t};
    case 2:
      return {r, 3.0 * t - 2.0, 1.0 - 3.0 * t, t};
    default:
      return {-1.0, 3.0, -3.0, 1.0};
  }
}

}  // namespace

HeightmapTerrain::HeightmapTerrain(HeightGrid grid) : grid_(std::move(grid)) {
  if (grid_.rows < 2 || grid_.cols < 2) throw std::invalid_argument("heightmap: needs at least 2×2 samples");
  if (grid_.heights.size() != static_cast<std::size_t>(grid_.rows) * static_cast<std::size_t>(grid_.cols))
    throw std::invalid_argument("heightmap: rows × cols heights expected");
  if (!(grid_.resolution > 0.0) || !std::isfinite(grid_.resolution))
    throw std::invalid_argument("heightmap: resolution must be positive");
  for (double h : grid_.heights)
    if (!std::isfinite(h)) throw std::invalid_argument("heightmap: heights must be finite");

  // The 2-D coefficients: splines along x through every row, then splines
  // along y through every column of those coefficients (the tensor product).
  const int rows = grid_.rows;
  const int wide = grid_.cols + 2;
  std::vector<double> along_x(static_cast<std::size_t>(rows * wide));
  for (int r = 0; r < rows; ++r) {
    const auto first = grid_.heights.begin() + r * grid_.cols;
    const std::vector<double> c = splineCoefficients(std::vector<double>(first, first + grid_.cols));
    std::copy(c.begin(), c.end(), along_x.begin() + r * wide);
  }
  coefficients_.assign(static_cast<std::size_t>((rows + 2) * wide), 0.0);
  std::vector<double> column(static_cast<std::size_t>(rows));
  for (int k = 0; k < wide; ++k) {
    for (int r = 0; r < rows; ++r) column[r] = along_x[r * wide + k];
    const std::vector<double> c = splineCoefficients(column);
    for (int r = 0; r < rows + 2; ++r) coefficients_[r * wide + k] = c[r];
  }
}

std::unique_ptr<Terrain> HeightmapTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "file", "resolution", "origin", "scale"});
  HeightGrid grid;
  grid.resolution = node["resolution"].within(limits::kFinestResolution, limits::kCoordinate, "m");
  if (node.has("origin")) grid.origin = node["origin"].asVector(2, limits::kCoordinate, "m");
  const double scale = node.has("scale") ? node["scale"].positive() : 1.0;

  const std::string path = filePath(node);
  GridSamples samples = readGridSamples(path, node["file"], scale);
  if (samples.format == GridSamples::Format::pgm) {
    if (!node.has("scale")) node.fail("scale (m per grey level) is required for a PGM heightmap");
    const double highest = *std::max_element(samples.values.begin(), samples.values.end());
    if (highest * scale > limits::kCoordinate)
      node["scale"].fail("lifts grey level " + quantityText(highest) + " of '" + path + "' beyond the " +
                         quantityText(limits::kCoordinate, "m") + " a height may have");
  }

  grid.rows = samples.rows;
  grid.cols = samples.cols;
  grid.heights = std::move(samples.values);
  for (double& h : grid.heights) h *= scale;
  return std::make_unique<HeightmapTerrain>(std::move(grid));
}

std::string HeightmapTerrain::filePath(const ConfigNode& node) {
  const ConfigNode file = node["file"];
  const std::string name = file.asText();
  if (name.empty()) file.fail("must name a file");
  return name.front() == '/' ? name : node.directory() + "/" + name;
}

double HeightmapTerrain::coefficient(int row, int col) const {
  return coefficients_[static_cast<std::size_t>((row + 1) * (grid_.cols + 2) + col + 1)];
}

HeightmapTerrain::Cell HeightmapTerrain::locate(double x, double y) const {
  Cell cell;
  const double u = (x - grid_.origin.x()) / grid_.resolution;
  const double v = (y - grid_.origin.y()) / grid_.resolution;
  const double u_max = grid_.cols - 1;
  const double v_max = grid_.rows - 1;
  cell.finite = std::isfinite(u) && std::isfinite(v);
  cell.clamped_x = u < 0.0 || u > u_max;
  cell.clamped_y = v < 0.0 || v > v_max;
  // Written so that a NaN falls into cell 0 (its value is then NaN, see partial).
  const double uc = u > 0.0 ? std::min(u, u_max) : 0.0;
  const double vc = v > 0.0 ? std::min(v, v_max) : 0.0;
  cell.col = std::min(static_cast<int>(std::floor(uc)), grid_.cols - 2);
  cell.row = std::min(static_cast<int>(std::floor(vc)), grid_.rows - 2);
  cell.t = uc - cell.col;
  cell.s = vc - cell.row;
  return cell;
}

/// h = Σ_ab c_{row−1+b, col−1+a} B_a(t) B_b(s) on the cell, with t = u − col
/// and u = (x − origin.x)/resolution, so every x derivative brings a factor
/// 1/resolution.
double HeightmapTerrain::partial(const Cell& cell, int mx, int my) const {
  if (!cell.finite) return std::numeric_limits<double>::quiet_NaN();
  if ((mx > 0 && cell.clamped_x) || (my > 0 && cell.clamped_y)) return 0.0;
  const std::array<double, 4> bx = basis(cell.t, mx);
  const std::array<double, 4> by = basis(cell.s, my);
  double sum = 0.0;
  for (int b = 0; b < 4; ++b) {
    double row_sum = 0.0;
    for (int a = 0; a < 4; ++a) row_sum += coefficient(cell.row - 1 + b, cell.col - 1 + a) * bx[a];
    sum += row_sum * by[b];
  }
  return sum / std::pow(grid_.resolution, mx + my);
}

double HeightmapTerrain::height(double x, double y) const { return partial(locate(x, y), 0, 0); }

Eigen::Vector2d HeightmapTerrain::gradient(double x, double y) const {
  const Cell cell = locate(x, y);
  return {partial(cell, 1, 0), partial(cell, 0, 1)};
}

Eigen::Matrix2d HeightmapTerrain::hessian(double x, double y) const {
  const Cell cell = locate(x, y);
  const double hxy = partial(cell, 1, 1);
  Eigen::Matrix2d H;
  H << partial(cell, 2, 0), hxy, hxy, partial(cell, 0, 2);
  return H;
}

Eigen::Vector4d HeightmapTerrain::thirdDerivatives(double x, double y) const {
  const Cell cell = locate(x, y);
  return {partial(cell, 3, 0), partial(cell, 2, 1), partial(cell, 1, 2), partial(cell, 0, 3)};
}

}  // namespace kleg
