#include "kleg/core/terrain/swing_terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kleg {
namespace {

/// The four uniform cubic B-spline weights at t ∈ [0, 1) of the nodes
/// i − 1 … i + 2 around u = i + t, and their first and second derivatives in t.
struct Weights {
  double w[3][4];  ///< [derivative order][node]
};

Weights cubicWeights(double t) {
  const double s = 1.0 - t, t2 = t * t;
  return {{{s * s * s / 6.0, (3.0 * t2 * t - 6.0 * t2 + 4.0) / 6.0, (-3.0 * t2 * t + 3.0 * t2 + 3.0 * t + 1.0) / 6.0,
            t2 * t / 6.0},
           {-0.5 * s * s, 1.5 * t2 - 2.0 * t, -1.5 * t2 + t + 0.5, 0.5 * t2},
           {s, 3.0 * t - 2.0, 1.0 - 3.0 * t, t}}};
}

/// Raises each refused sample of one grid line (a row or a column) to the
/// height of the allowed ground on either side of its refused stretch,
/// interpolated linearly between the two edges (the one edge at a border).
void bridgeRefused(std::vector<double>& height, const std::vector<char>& allowed, int first, int count, int stride) {
  const auto at = [&](int k) { return static_cast<std::size_t>(first + k * stride); };
  for (int k = 0; k < count;) {
    if (allowed[at(k)]) {
      ++k;
      continue;
    }
    int end = k;
    while (end < count && !allowed[at(end)]) ++end;
    const bool before = k > 0, after = end < count;
    if (before || after) {
      const double low = before ? height[at(k - 1)] : height[at(end)];
      const double high = after ? height[at(end)] : height[at(k - 1)];
      for (int q = k; q < end; ++q) {
        const double f = static_cast<double>(q - k + 1) / (end - k + 1);
        height[at(q)] = std::max(height[at(q)], low + f * (high - low));
      }
    }
    k = end;
  }
}

/// Range maxima of one line of samples in O(1) per query (a sparse table).
class RangeMax {
 public:
  RangeMax(const double* values, int count) {
    levels_.emplace_back(values, values + count);
    for (int width = 1; 2 * width <= count; width *= 2) {
      const std::vector<double>& last = levels_.back();
      std::vector<double> next(static_cast<std::size_t>(count - 2 * width + 1));
      for (std::size_t i = 0; i < next.size(); ++i)
        next[i] = std::max(last[i], last[i + static_cast<std::size_t>(width)]);
      levels_.push_back(std::move(next));
    }
  }
  /// The largest value of [first, last], both inside the line.
  double operator()(int first, int last) const {
    int level = 0;
    while ((2 << level) <= last - first + 1) ++level;
    const std::vector<double>& v = levels_[static_cast<std::size_t>(level)];
    return std::max(v[static_cast<std::size_t>(first)], v[static_cast<std::size_t>(last - (1 << level) + 1)]);
  }

 private:
  std::vector<std::vector<double>> levels_;
};

}  // namespace

double swingDiscRadius(double foot_radius, double largest_step) { return foot_radius + 0.5 * largest_step; }

SwingTerrain::SwingTerrain(const Terrain& terrain, double radius, const Eigen::AlignedBox2d& region)
    : radius_(radius), spacing_(kSwingTerrainSpacing) {
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("swing terrain: radius must be finite and ≥ 0");
  if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite())
    throw std::invalid_argument("swing terrain: the region must be finite and not empty");
  // Coefficient nodes cover the region and the B-spline's reach of 2δ beyond
  // it; samples cover those nodes and the dilation's reach R beyond them.
  int reach = 0;  // R in spacings, rounded down
  double dilation = 0.0;
  for (;;) {
    dilation = radius + 3.0 * std::sqrt(2.0) * spacing_;
    const Eigen::Vector2d extent = region.sizes() / spacing_;
    const double margin = std::floor(dilation / spacing_);
    const double samples = (std::ceil(extent.x()) + 5.0 + 2.0 * margin) * (std::ceil(extent.y()) + 5.0 + 2.0 * margin);
    if (samples <= kSwingTerrainNodes && margin <= kSwingTerrainReach) {
      columns_ = static_cast<int>(std::ceil(extent.x())) + 5;
      rows_ = static_cast<int>(std::ceil(extent.y())) + 5;
      reach = static_cast<int>(margin);
      break;
    }
    spacing_ *= 1.25;
  }
  origin_ = region.min() - Eigen::Vector2d::Constant(2.0 * spacing_);
  const std::size_t nodes = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);

  // Level ground that refuses no foothold: every sample is the one height, and
  // so is every node's largest sample. Sampling it would be most of a check's
  // setup on flat ground.
  if (terrain.hasConstantNormal() && !terrain.refusesFootholds() &&
      terrain.gradient(origin_.x(), origin_.y()) == Eigen::Vector2d::Zero()) {
    coefficients_.assign(nodes, terrain.height(origin_.x(), origin_.y()));
    return;
  }

  // 1. Samples, sample (I, J) at origin + (I − reach, J − reach) δ; gaps bridged.
  const int sample_columns = columns_ + 2 * reach, sample_rows = rows_ + 2 * reach;
  std::vector<double> sample(static_cast<std::size_t>(sample_columns) * static_cast<std::size_t>(sample_rows));
  std::vector<char> allowed(sample.size());
  bool refused = false;
  for (int J = 0; J < sample_rows; ++J)
    for (int I = 0; I < sample_columns; ++I) {
      const double x = origin_.x() + (I - reach) * spacing_, y = origin_.y() + (J - reach) * spacing_;
      const std::size_t k = static_cast<std::size_t>(J * sample_columns + I);
      sample[k] = terrain.height(x, y);
      allowed[k] = terrain.footholdAllowed(x, y);
      refused = refused || !allowed[k];
    }
  if (refused) {  // the edges are allowed samples, which bridging leaves as they are
    for (int J = 0; J < sample_rows; ++J) bridgeRefused(sample, allowed, J * sample_columns, sample_columns, 1);
    for (int I = 0; I < sample_columns; ++I) bridgeRefused(sample, allowed, I, sample_rows, sample_columns);
  }

  // 2. Each node takes the largest sample within R: per sample row, the
  // chord of the disc that row cuts, as one range maximum.
  std::vector<int> chord(static_cast<std::size_t>(2 * reach + 1));
  const double reach2 = (dilation / spacing_) * (dilation / spacing_);
  for (int d = -reach; d <= reach; ++d)
    chord[static_cast<std::size_t>(d + reach)] = static_cast<int>(std::floor(std::sqrt(std::max(0.0, reach2 - d * d))));
  coefficients_.assign(nodes, -std::numeric_limits<double>::infinity());
  for (int J = 0; J < sample_rows; ++J) {
    const RangeMax line(sample.data() + static_cast<std::size_t>(J) * static_cast<std::size_t>(sample_columns),
                        sample_columns);
    for (int j = std::max(0, J - 2 * reach); j <= std::min(rows_ - 1, J); ++j) {
      const int w = chord[static_cast<std::size_t>(J - j)];  // row offset J − (j + reach), shifted by reach
      double* node = coefficients_.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_);
      for (int i = 0; i < columns_; ++i) node[i] = std::max(node[i], line(i + reach - w, i + reach + w));
    }
  }
}

double SwingTerrain::coefficient(int i, int j) const {
  i = std::clamp(i, 0, columns_ - 1);
  j = std::clamp(j, 0, rows_ - 1);
  return coefficients_[static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(i)];
}

SwingTerrain::Evaluation SwingTerrain::evaluate(double x, double y, int order) const {
  Evaluation e;
  if (!std::isfinite(x) || !std::isfinite(y)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    e.value = nan;
    e.gradient.setConstant(nan);
    e.hessian.setConstant(nan);
    return e;
  }
  // Beyond a node or two past the grid every coefficient read is the border's,
  // so u is clamped there (keeping the casts in range) without changing h̄.
  const double u = std::clamp((x - origin_.x()) / spacing_, -3.0, columns_ + 2.0);
  const double v = std::clamp((y - origin_.y()) / spacing_, -3.0, rows_ + 2.0);
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  const Weights wx = cubicWeights(u - i), wy = cubicWeights(v - j);
  double sum[3][3] = {};  // [order in x][order in y]
  for (int b = 0; b < 4; ++b) {
    double row[3] = {};
    for (int a = 0; a < 4; ++a) {
      const double c = coefficient(i - 1 + a, j - 1 + b);
      for (int p = 0; p <= order; ++p) row[p] += wx.w[p][a] * c;
    }
    for (int p = 0; p <= order; ++p)
      for (int q = 0; p + q <= order; ++q) sum[p][q] += wy.w[q][b] * row[p];
  }
  const double inv = 1.0 / spacing_;
  e.value = sum[0][0];
  e.gradient = Eigen::Vector2d(sum[1][0], sum[0][1]) * inv;
  e.hessian << sum[2][0], sum[1][1], sum[1][1], sum[0][2];
  e.hessian *= inv * inv;
  return e;
}

double SwingTerrain::height(double x, double y) const { return evaluate(x, y, 0).value; }
Eigen::Vector2d SwingTerrain::gradient(double x, double y) const { return evaluate(x, y, 1).gradient; }
Eigen::Matrix2d SwingTerrain::hessian(double x, double y) const { return evaluate(x, y, 2).hessian; }

}  // namespace kleg
