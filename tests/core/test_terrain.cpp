// Terrains, the surface frame, the terrain registry and no-go regions.
// Every derivative is checked against central differences of the order below
// it, at seeded random points that include the smoothed edges.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/input/error.h"
#include "kleg/core/terrain/no_go_region.h"
#include "kleg/core/terrain/terrain.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/gap_terrain.h"
#include "kleg/core/terrain/heightmap_terrain.h"
#include "kleg/core/terrain/rough_terrain.h"
#include "kleg/core/terrain/slope_terrain.h"
#include "kleg/core/terrain/smooth_edge.h"
#include "kleg/core/terrain/stairs_terrain.h"
#include "kleg/core/terrain/step_terrain.h"
#include "kleg/core/terrain/stones_terrain.h"

namespace kleg {
namespace {

namespace fs = std::filesystem;

/// The environment.terrain node of a scenario `file` whose terrain is
/// `terrain_yaml` (a flow mapping).
ConfigNode terrainNodeIn(const std::string& file, const std::string& terrain_yaml) {
  const ConfigNode root = ConfigNode::loadString("environment:\n  terrain: " + terrain_yaml + "\n", file);
  return root["environment"]["terrain"];
}

ConfigNode terrainNode(const std::string& terrain_yaml) { return terrainNodeIn("scenario.yaml", terrain_yaml); }

/// A fresh folder for the files one test writes, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("kleg-terrain-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path() const { return path_.string(); }

  /// Writes `content` byte for byte to `name` in the folder; returns its path.
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path file = path_ / name;
    std::ofstream out(file, std::ios::binary);
    out << content;
    return file.string();
  }

  /// The terrain node of a scenario in this folder whose environment.terrain
  /// is `terrain_yaml` (a flow mapping).
  ConfigNode terrainNode(const std::string& terrain_yaml) const {
    return terrainNodeIn((path_ / "scenario.yaml").string(), terrain_yaml);
  }

 private:
  fs::path path_;
};

/// Expects `action` to throw InputError whose message contains every one of `parts`.
void expectInputError(const std::function<void()>& action, std::initializer_list<std::string> parts) {
  try {
    action();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts)
      EXPECT_NE(message.find(part), std::string::npos) << message << "\n  lacks: " << part;
  }
}

// ---------------------------------------------------------------------------
// Derivatives against finite differences.

/// A terrain with the scales that bound its derivatives: order k is at most
/// about height_scale / length_scale^k, which sets the tolerances.
struct DerivativeCase {
  std::string name;
  std::shared_ptr<const Terrain> terrain;
  double height_scale;  ///< [m]
  double length_scale;  ///< [m], the shortest length over which h changes
  std::function<Eigen::Vector2d(std::mt19937&)> sample;
};

double uniform(std::mt19937& generator, double low, double high) {
  return low + (high - low) * (static_cast<double>(generator()) / 4294967296.0);
}

/// A point with x uniform in [x0, x1] or, every other time, within one band
/// width of one of the `edges`; y uniform in [−1, 1].
std::function<Eigen::Vector2d(std::mt19937&)> aroundEdges(double x0, double x1, std::vector<double> edges) {
  return [=](std::mt19937& g) {
    const double y = uniform(g, -1.0, 1.0);
    if (edges.empty() || g() % 2 == 0) return Eigen::Vector2d(uniform(g, x0, x1), y);
    const double edge = edges[g() % edges.size()];
    return Eigen::Vector2d(uniform(g, edge - kEdgeSmoothingWidth, edge + kEdgeSmoothingWidth), y);
  };
}

HeightGrid testGrid() {
  HeightGrid grid;
  grid.rows = 5;
  grid.cols = 6;
  grid.resolution = 0.1;
  grid.origin = {-0.2, 0.3};
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) grid.heights.push_back(0.05 * std::sin(1.3 * c + 0.7 * r) + 0.01 * r * c);
  return grid;
}

std::vector<DerivativeCase> derivativeCases() {
  const double w = kEdgeSmoothingWidth;
  std::vector<DerivativeCase> cases;
  cases.push_back({"flat", std::make_shared<FlatTerrain>(0.2), 1.0, 1.0, aroundEdges(-2.0, 2.0, {})});
  cases.push_back({"slope", std::make_shared<SlopeTerrain>(0.4, 0.3), 0.3 * w, w, aroundEdges(-0.5, 2.0, {0.4})});
  cases.push_back({"step", std::make_shared<StepTerrain>(0.5, 0.15), 0.15, w, aroundEdges(-0.5, 1.5, {0.5})});
  cases.push_back({"step down", std::make_shared<StepTerrain>(-0.3, -0.08), 0.08, w, aroundEdges(-1.0, 1.0, {-0.3})});
  cases.push_back({"stairs", std::make_shared<StairsTerrain>(0.2, 0.12, 0.25, 4), 0.12, w,
                   aroundEdges(-0.5, 2.0, {0.2, 0.45, 0.7, 0.95})});
  cases.push_back({"gap", std::make_shared<GapTerrain>(0.3, 0.2), 1.0, 1.0, aroundEdges(-1.0, 1.0, {0.3, 0.5})});
  const double amplitude = 0.03;
  const double wavelength = 0.4;
  cases.push_back({"rough", std::make_shared<RoughTerrain>(amplitude, wavelength, 7u),
                   amplitude * std::sqrt(2.0 * kRoughComponents),
                   wavelength / (2.0 * M_PI * std::sqrt(2.0)), aroundEdges(-3.0, 3.0, {})});
  const HeightGrid grid = testGrid();
  cases.push_back({"heightmap", std::make_shared<HeightmapTerrain>(grid), 0.1, grid.resolution,
                   [grid](std::mt19937& g) {
                     // Inside a cell, away from its borders, where the third derivatives jump.
                     const int col = static_cast<int>(g() % (grid.cols - 1));
                     const int row = static_cast<int>(g() % (grid.rows - 1));
                     return Eigen::Vector2d(grid.origin.x() + (col + uniform(g, 0.01, 0.99)) * grid.resolution,
                                            grid.origin.y() + (row + uniform(g, 0.01, 0.99)) * grid.resolution);
                   }});
  // Stones: near a side, a corner or a rim, within one band width.
  std::vector<Stone> stones(3);
  stones[0].vertices = {{0.0, 0.0}, {0.3, 0.0}, {0.3, 0.3}, {0.0, 0.3}};
  stones[0].height = 0.1;
  stones[1].vertices = {{0.5, -0.2}, {0.9, -0.1}, {0.6, 0.2}};
  stones[1].height = 0.04;
  stones[2].shape = Stone::Shape::circle;
  stones[2].center = {1.2, 0.1};
  stones[2].radius = 0.15;
  cases.push_back({"stones", std::make_shared<StonesTerrain>(stones, 1.0), 1.1, w, [stones, w](std::mt19937& g) {
                     const Stone& stone = stones[g() % stones.size()];
                     const Eigen::Vector2d jitter(uniform(g, -w, w), uniform(g, -w, w));
                     if (stone.shape == Stone::Shape::circle) {
                       const double angle = uniform(g, 0.0, 2.0 * M_PI);
                       return Eigen::Vector2d(stone.center + stone.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)) + jitter);
                     }
                     const std::size_t e = g() % stone.vertices.size();
                     const Eigen::Vector2d& a = stone.vertices[e];
                     const Eigen::Vector2d& b = stone.vertices[(e + 1) % stone.vertices.size()];
                     const double along = g() % 4 == 0 ? 0.0 : uniform(g, 0.0, 1.0);  // a corner one time in four
                     return Eigen::Vector2d(a + along * (b - a) + jitter);
                   }});
  return cases;
}

constexpr int kSamplesPerTerrain = 400;
/// Finite-difference step relative to the terrain's length scale.
constexpr double kRelativeStep = 1e-4;
/// Allowed error relative to height_scale / length_scale^k.
constexpr double kDerivativeTolerance = 1e-4;

TEST(TerrainDerivatives, MatchCentralDifferencesForEveryType) {
  for (const DerivativeCase& c : derivativeCases()) {
    SCOPED_TRACE(c.name);
    std::mt19937 generator(42);
    const double d = kRelativeStep * c.length_scale;
    const auto bound = [&](int order) {
      return kDerivativeTolerance * c.height_scale / std::pow(c.length_scale, order);
    };
    const Eigen::Vector2d ex(d, 0.0);
    const Eigen::Vector2d ey(0.0, d);
    for (int k = 0; k < kSamplesPerTerrain; ++k) {
      const Eigen::Vector2d p = c.sample(generator);
      const Terrain& t = *c.terrain;
      const auto h = [&](const Eigen::Vector2d& q) { return t.height(q.x(), q.y()); };
      const auto g = [&](const Eigen::Vector2d& q) { return t.gradient(q.x(), q.y()); };
      const auto H = [&](const Eigen::Vector2d& q) { return t.hessian(q.x(), q.y()); };

      const Eigen::Vector2d grad = g(p);
      const Eigen::Vector2d fd_grad((h(p + ex) - h(p - ex)) / (2 * d), (h(p + ey) - h(p - ey)) / (2 * d));
      EXPECT_LE((grad - fd_grad).cwiseAbs().maxCoeff(), bound(1)) << "gradient at " << p.transpose();

      const Eigen::Matrix2d hess = H(p);
      EXPECT_EQ(hess(0, 1), hess(1, 0));
      Eigen::Matrix2d fd_hess;
      fd_hess.col(0) = (g(p + ex) - g(p - ex)) / (2 * d);
      fd_hess.col(1) = (g(p + ey) - g(p - ey)) / (2 * d);
      EXPECT_LE((hess - fd_hess).cwiseAbs().maxCoeff(), bound(2)) << "hessian at " << p.transpose();

      const Eigen::Vector4d third = t.thirdDerivatives(p.x(), p.y());
      const Eigen::Matrix2d dHx = (H(p + ex) - H(p - ex)) / (2 * d);
      const Eigen::Matrix2d dHy = (H(p + ey) - H(p - ey)) / (2 * d);
      // h_xxx, h_xxy (twice), h_xyy (twice), h_yyy.
      const Eigen::Matrix<double, 6, 1> fd_third =
          (Eigen::Matrix<double, 6, 1>() << dHx(0, 0), dHy(0, 0), dHx(0, 1), dHy(0, 1), dHx(1, 1), dHy(1, 1))
              .finished();
      const Eigen::Matrix<double, 6, 1> exact =
          (Eigen::Matrix<double, 6, 1>() << third[0], third[1], third[1], third[2], third[2], third[3]).finished();
      EXPECT_LE((exact - fd_third).cwiseAbs().maxCoeff(), bound(3)) << "third derivatives at " << p.transpose();
    }
  }
}

TEST(TerrainFrame, IsOrthonormalAndFollowsTheSurface) {
  for (const DerivativeCase& c : derivativeCases()) {
    SCOPED_TRACE(c.name);
    std::mt19937 generator(3);
    for (int k = 0; k < kSamplesPerTerrain; ++k) {
      const Eigen::Vector2d p = c.sample(generator);
      const SurfaceFrame f = c.terrain->frame(p.x(), p.y());
      const Eigen::Vector2d g = c.terrain->gradient(p.x(), p.y());
      const Eigen::Vector3d along_x(1.0, 0.0, g.x());
      const Eigen::Vector3d along_y(0.0, 1.0, g.y());
      const Eigen::Vector3d t1 = f.R.col(0);
      const Eigen::Vector3d n = f.R.col(2);
      EXPECT_LE((f.R.transpose() * f.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_NEAR(f.R.determinant(), 1.0, 1e-12);
      EXPECT_LE(std::abs(n.dot(along_x)), 1e-12 * along_x.norm());
      EXPECT_LE(std::abs(n.dot(along_y)), 1e-12 * along_y.norm());
      EXPECT_GT(n.z(), 0.0);
      EXPECT_LE(t1.cross(along_x).norm(), 1e-12 * along_x.norm());
      EXPECT_GT(t1.x(), 0.0);
    }
  }
}

TEST(TerrainFrame, FlatGroundGivesTheIdentity) {
  const SurfaceFrame f = FlatTerrain(0.3).frame(1.0, -2.0);
  EXPECT_TRUE(f.R.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  for (const Eigen::Matrix3d& d : f.dR) EXPECT_EQ(d.cwiseAbs().maxCoeff(), 0.0);
  for (const Eigen::Matrix3d& d : f.d2R) EXPECT_EQ(d.cwiseAbs().maxCoeff(), 0.0);
}

TEST(TerrainFrame, IsConstantExactlyWhereTheTerrainSaysItsNormalIs) {
  for (const DerivativeCase& c : derivativeCases()) {
    SCOPED_TRACE(c.name);
    std::mt19937 generator(5);
    const Eigen::Vector2d first = c.sample(generator);
    const SurfaceFrame reference = c.terrain->frame(first.x(), first.y());
    double largest_change = 0.0;
    for (int k = 0; k < kSamplesPerTerrain; ++k) {
      const Eigen::Vector2d p = c.sample(generator);
      largest_change = std::max(largest_change, (c.terrain->frame(p.x(), p.y()).R - reference.R).cwiseAbs().maxCoeff());
    }
    // Only the level planes claim it; every other type bends somewhere (a slope at its edge).
    EXPECT_EQ(c.terrain->hasConstantNormal(), c.name == "flat" || c.name == "gap");
    if (c.terrain->hasConstantNormal()) {
      EXPECT_EQ(largest_change, 0.0);
    } else {
      EXPECT_GT(largest_change, 1e-3);
    }
  }
}

TEST(TerrainFrame, KnownNormalOnAPlane) {
  // On the slope, past the band, n ∝ (−grade, 0, 1).
  const double grade = 0.5;
  const SurfaceFrame f = SlopeTerrain(0.0, grade).frame(1.0, 0.0);
  EXPECT_TRUE(f.R.col(2).isApprox(Eigen::Vector3d(-grade, 0.0, 1.0).normalized(), 1e-14));
  EXPECT_TRUE(f.R.col(1).isApprox(Eigen::Vector3d::UnitY(), 1e-14));
}

TEST(TerrainFrame, DerivativesMatchCentralDifferences) {
  for (const DerivativeCase& c : derivativeCases()) {
    SCOPED_TRACE(c.name);
    std::mt19937 generator(11);
    const double d = kRelativeStep * c.length_scale;
    // dR is bounded by |∇²h| and d2R by |∇³h| + |∇²h|².
    const double d1_scale = c.height_scale / std::pow(c.length_scale, 2);
    const double d2_scale = c.height_scale / std::pow(c.length_scale, 3) + d1_scale * d1_scale;
    const Terrain& t = *c.terrain;
    for (int k = 0; k < kSamplesPerTerrain; ++k) {
      const Eigen::Vector2d p = c.sample(generator);
      const SurfaceFrame f = t.frame(p.x(), p.y());
      const SurfaceFrame fx_plus = t.frame(p.x() + d, p.y());
      const SurfaceFrame fx_minus = t.frame(p.x() - d, p.y());
      const SurfaceFrame fy_plus = t.frame(p.x(), p.y() + d);
      const SurfaceFrame fy_minus = t.frame(p.x(), p.y() - d);

      const Eigen::Matrix3d fd_dx = (fx_plus.R - fx_minus.R) / (2 * d);
      const Eigen::Matrix3d fd_dy = (fy_plus.R - fy_minus.R) / (2 * d);
      EXPECT_LE((f.dR[0] - fd_dx).cwiseAbs().maxCoeff(), kDerivativeTolerance * d1_scale) << p.transpose();
      EXPECT_LE((f.dR[1] - fd_dy).cwiseAbs().maxCoeff(), kDerivativeTolerance * d1_scale) << p.transpose();

      const Eigen::Matrix3d fd_dxx = (fx_plus.dR[0] - fx_minus.dR[0]) / (2 * d);
      const Eigen::Matrix3d fd_dxy = (fy_plus.dR[0] - fy_minus.dR[0]) / (2 * d);
      const Eigen::Matrix3d fd_dyx = (fx_plus.dR[1] - fx_minus.dR[1]) / (2 * d);
      const Eigen::Matrix3d fd_dyy = (fy_plus.dR[1] - fy_minus.dR[1]) / (2 * d);
      EXPECT_LE((f.d2R[0] - fd_dxx).cwiseAbs().maxCoeff(), kDerivativeTolerance * d2_scale) << p.transpose();
      EXPECT_LE((f.d2R[1] - fd_dxy).cwiseAbs().maxCoeff(), kDerivativeTolerance * d2_scale) << p.transpose();
      EXPECT_LE((f.d2R[1] - fd_dyx).cwiseAbs().maxCoeff(), kDerivativeTolerance * d2_scale) << p.transpose();
      EXPECT_LE((f.d2R[2] - fd_dyy).cwiseAbs().maxCoeff(), kDerivativeTolerance * d2_scale) << p.transpose();
    }
  }
}

TEST(TerrainFrame, SecondDerivativesMatchDifferencesOfTheFrameItself) {
  // d2R against second differences of R, independent of dR.
  const RoughTerrain rough(0.04, 0.5, 5u);
  const double d = 1e-4;
  std::mt19937 generator(8);
  for (int k = 0; k < 50; ++k) {
    const double x = uniform(generator, -2.0, 2.0);
    const double y = uniform(generator, -2.0, 2.0);
    const auto R = [&](double dx, double dy) { return rough.frame(x + dx, y + dy).R; };
    const SurfaceFrame f = rough.frame(x, y);
    const Eigen::Matrix3d fd_xx = (R(d, 0) - 2 * R(0, 0) + R(-d, 0)) / (d * d);
    const Eigen::Matrix3d fd_yy = (R(0, d) - 2 * R(0, 0) + R(0, -d)) / (d * d);
    const Eigen::Matrix3d fd_xy = (R(d, d) - R(d, -d) - R(-d, d) + R(-d, -d)) / (4 * d * d);
    EXPECT_LE((f.d2R[0] - fd_xx).cwiseAbs().maxCoeff(), 1e-4 * (1.0 + f.d2R[0].cwiseAbs().maxCoeff()));
    EXPECT_LE((f.d2R[1] - fd_xy).cwiseAbs().maxCoeff(), 1e-4 * (1.0 + f.d2R[1].cwiseAbs().maxCoeff()));
    EXPECT_LE((f.d2R[2] - fd_yy).cwiseAbs().maxCoeff(), 1e-4 * (1.0 + f.d2R[2].cwiseAbs().maxCoeff()));
  }
}

// ---------------------------------------------------------------------------
// Shapes of the piecewise terrains.

TEST(StepTerrain, IsC3AcrossTheBandAndExactOutsideIt) {
  const double edge = 0.5;
  const double rise = 0.15;
  const StepTerrain step(edge, rise);
  const double half = kEdgeSmoothingWidth / 2;
  const double eps = 1e-12;
  for (double end : {edge - half, edge + half}) {
    for (int order = 0; order <= 3; ++order) {
      const auto value = [&](double x) {
        switch (order) {
          case 0: return step.height(x, 0.0);
          case 1: return step.gradient(x, 0.0).x();
          case 2: return step.hessian(x, 0.0)(0, 0);
          default: return step.thirdDerivatives(x, 0.0)[0];
        }
      };
      const double scale = rise / std::pow(kEdgeSmoothingWidth, order);
      EXPECT_NEAR(value(end - eps), value(end + eps), 1e-6 * scale) << "order " << order << " at " << end;
    }
  }
  // Exact just outside the band (at its very ends s rounds to either side).
  const double outside = half + 1e-9;
  EXPECT_EQ(step.height(edge - outside, 0.0), 0.0);
  EXPECT_EQ(step.height(edge - 0.3, 0.7), 0.0);
  EXPECT_EQ(step.height(edge + outside, 0.0), rise);
  EXPECT_EQ(step.height(edge + 0.3, -0.7), rise);
  EXPECT_NEAR(step.height(edge, 0.0), rise / 2, 1e-15);
  EXPECT_EQ(step.gradient(edge + outside, 0.0).norm(), 0.0);
  EXPECT_EQ(step.hessian(edge - outside, 0.0).norm(), 0.0);
  EXPECT_EQ(step.thirdDerivatives(edge + outside, 0.0).norm(), 0.0);
  // Monotone across the band.
  double previous = 0.0;
  for (double x = edge - half; x <= edge + half; x += kEdgeSmoothingWidth / 100) {
    EXPECT_GE(step.height(x, 0.0), previous);
    previous = step.height(x, 0.0);
  }
}

TEST(SlopeTerrain, IsZeroBeforeAndExactAfterTheBand) {
  const SlopeTerrain slope(1.0, -0.2);
  const double half = kEdgeSmoothingWidth / 2;
  const double outside = half + 1e-9;
  EXPECT_EQ(slope.height(1.0 - outside, 0.0), 0.0);
  EXPECT_EQ(slope.height(0.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(slope.height(3.0, 0.0), -0.4);
  EXPECT_EQ(slope.height(1.0 + outside, 0.0), -0.2 * (1.0 + outside - 1.0));
  EXPECT_NEAR(slope.height(1.0 + half, 0.0), -0.2 * half, 1e-15);
  EXPECT_DOUBLE_EQ(slope.gradient(2.0, 5.0).x(), -0.2);
  EXPECT_EQ(slope.hessian(2.0, 5.0).norm(), 0.0);
}

TEST(StairsTerrain, ClimbsStepsTimesRise) {
  const double start = 0.2, rise = 0.12, run = 0.25;
  const int steps = 4;
  const StairsTerrain stairs(start, rise, run, steps);
  EXPECT_EQ(stairs.height(start - 0.1, 0.0), 0.0);
  for (int j = 0; j < steps; ++j) EXPECT_NEAR(stairs.height(start + (j + 0.5) * run, 0.3), (j + 1) * rise, 1e-15);
  EXPECT_NEAR(stairs.height(start + steps * run + 5.0, 0.0), steps * rise, 1e-15);
  EXPECT_NEAR(stairs.height(start + 2 * run, 0.0), 2.5 * rise, 1e-12);  // middle of the third edge
  EXPECT_THROW(StairsTerrain(0.0, 0.1, kEdgeSmoothingWidth / 2, 3), std::invalid_argument);
}

TEST(GapTerrain, ForbidsFootholdsInsideOnly) {
  const GapTerrain gap(0.3, 0.2);
  EXPECT_TRUE(gap.footholdAllowed(0.299, 0.0));
  EXPECT_FALSE(gap.footholdAllowed(0.3, 0.0));
  EXPECT_FALSE(gap.footholdAllowed(0.4, 5.0));
  EXPECT_FALSE(gap.footholdAllowed(0.5, -1.0));
  EXPECT_TRUE(gap.footholdAllowed(0.501, 0.0));
  EXPECT_EQ(gap.height(0.4, 0.0), 0.0);
  EXPECT_TRUE(FlatTerrain().footholdAllowed(0.4, 0.0));
  EXPECT_TRUE(StepTerrain(0.3, 0.1).footholdAllowed(0.3, 0.0));
}

TEST(RoughTerrain, IsRepeatableForASeedAndDiffersForAnother) {
  const RoughTerrain a(0.03, 0.4, 12u);
  const RoughTerrain b(0.03, 0.4, 12u);
  const RoughTerrain other(0.03, 0.4, 13u);
  std::mt19937 generator(1);
  double difference = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double x = uniform(generator, -5.0, 5.0);
    const double y = uniform(generator, -5.0, 5.0);
    EXPECT_EQ(a.height(x, y), b.height(x, y));
    EXPECT_EQ(a.gradient(x, y), b.gradient(x, y));
    difference = std::max(difference, std::abs(a.height(x, y) - other.height(x, y)));
  }
  EXPECT_GT(difference, 0.01);
}

TEST(RoughTerrain, HasTheRequestedRmsHeight) {
  const double amplitude = 0.05;
  const double wavelength = 0.3;
  const RoughTerrain rough(amplitude, wavelength, 4u);
  // Mean of h² over a square many wavelengths wide, on a fine grid.
  const int n = 400;
  const double side = 60 * wavelength;
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double h = rough.height(side * i / n, side * j / n);
      sum += h;
      sum_squares += h * h;
    }
  }
  const double count = static_cast<double>(n) * n;
  EXPECT_NEAR(std::sqrt(sum_squares / count), amplitude, 0.1 * amplitude);
  EXPECT_NEAR(sum / count, 0.0, 0.1 * amplitude);
}

TEST(RoughTerrain, SeedOneGivesTheRecordedGround) {
  // The draws do not depend on the standard library, so this holds on every
  // platform (up to the last bits of sin).
  constexpr double kRecordedRoughHeight = 0.012788148189690065;  // [m]
  const RoughTerrain rough(0.03, 0.4, 1u);
  EXPECT_NEAR(rough.height(0.3, 0.7), kRecordedRoughHeight, 1e-12);
}

// ---------------------------------------------------------------------------
// Heightmaps.

TEST(HeightmapTerrain, InterpolatesTheGridAndIsC2) {
  const HeightGrid grid = testGrid();
  const HeightmapTerrain map(grid);
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c)
      EXPECT_NEAR(map.height(grid.origin.x() + c * grid.resolution, grid.origin.y() + r * grid.resolution),
                  grid.at(r, c), 1e-13)
          << r << ", " << c;
  // Across an inner cell border in x and in y: h, ∇h and ∇²h agree.
  const double eps = 1e-10;
  const Eigen::Vector2d borders[] = {{grid.origin.x() + 2 * grid.resolution, grid.origin.y() + 0.137},
                                     {grid.origin.x() + 0.219, grid.origin.y() + 3 * grid.resolution}};
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    step[axis] = eps;
    const Eigen::Vector2d a = borders[axis] - step;
    const Eigen::Vector2d b = borders[axis] + step;
    EXPECT_NEAR(map.height(a.x(), a.y()), map.height(b.x(), b.y()), 1e-9);
    EXPECT_LE((map.gradient(a.x(), a.y()) - map.gradient(b.x(), b.y())).norm(), 1e-7);
    EXPECT_LE((map.hessian(a.x(), a.y()) - map.hessian(b.x(), b.y())).norm(), 1e-5);
  }
}

TEST(HeightmapTerrain, ClampsOutsideTheGrid) {
  const HeightGrid grid = testGrid();
  const HeightmapTerrain map(grid);
  const double x_end = grid.origin.x() + (grid.cols - 1) * grid.resolution;
  const double y_mid = grid.origin.y() + 0.23;
  EXPECT_DOUBLE_EQ(map.height(x_end + 3.0, y_mid), map.height(x_end, y_mid));
  EXPECT_EQ(map.gradient(x_end + 3.0, y_mid).x(), 0.0);
  EXPECT_DOUBLE_EQ(map.gradient(x_end + 3.0, y_mid).y(), map.gradient(x_end, y_mid).y());
  EXPECT_DOUBLE_EQ(map.height(grid.origin.x() - 1.0, grid.origin.y() - 1.0), grid.at(0, 0));
  EXPECT_EQ(map.gradient(grid.origin.x() - 1.0, grid.origin.y() - 1.0).norm(), 0.0);
  EXPECT_TRUE(std::isnan(map.height(std::nan(""), 0.0)));
}

TEST(HeightmapTerrain, LoadsACsvRelativeToTheScenario) {
  TempDir dir;
  dir.write("heights.csv", "# heights in m\n0.0, 0.1, 0.2\n0.3,0.4,0.5\r\n\n0.6,0.7,0.8\n");
  const auto terrain =
      makeTerrain(dir.terrainNode("{type: heightmap, file: heights.csv, resolution: 0.5, origin: [1.0, -1.0]}"));
  ASSERT_EQ(terrain->type(), "heightmap");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(terrain->height(1.0 + 0.5 * c, -1.0 + 0.5 * r), 0.1 * (3 * r + c), 1e-14);
  const auto scaled = makeTerrain(dir.terrainNode("{type: heightmap, file: heights.csv, resolution: 0.5, scale: 2}"));
  EXPECT_NEAR(scaled->height(0.5, 0.5), 0.8, 1e-14);
}

TEST(HeightmapTerrain, LoadsPgmFiles) {
  TempDir dir;
  // 3 wide, 2 high; grey levels 0..5 in row order.
  dir.write("ascii.pgm", "P2\n# a comment\n3 2\n255\n0 10 20\n30 40 50\n");
  std::string binary8 = "P5\n3 2\n255\n";
  for (int v : {0, 10, 20, 30, 40, 50}) binary8.push_back(static_cast<char>(v));
  dir.write("binary8.pgm", binary8);
  std::string binary16 = "P5 3 2 65535\n";
  for (int v : {0, 1000, 2000, 3000, 4000, 50000}) {
    binary16.push_back(static_cast<char>(v >> 8));
    binary16.push_back(static_cast<char>(v & 0xff));
  }
  dir.write("binary16.pgm", binary16);

  for (const std::string file : {"ascii.pgm", "binary8.pgm"}) {
    SCOPED_TRACE(file);
    const auto t = makeTerrain(dir.terrainNode("{type: heightmap, file: " + file + ", resolution: 0.1, scale: 0.01}"));
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(t->height(0.1 * c, 0.1 * r), 0.01 * 10 * (3 * r + c), 1e-14);
  }
  const auto t16 = makeTerrain(
      dir.terrainNode("{type: heightmap, file: '" + dir.path() + "/binary16.pgm', resolution: 0.1, scale: 1.0e-5}"));
  EXPECT_NEAR(t16->height(0.1, 0.0), 0.01, 1e-14);
  EXPECT_NEAR(t16->height(0.2, 0.1), 0.5, 1e-14);
}

TEST(HeightmapTerrain, BadFilesAreInputErrorsNamingFileAndKey) {
  TempDir dir;
  const std::string key = "environment.terrain.file";
  const auto load = [&](const std::string& file, const std::string& extra = "") {
    return [&dir, file, extra] {
      makeTerrain(dir.terrainNode("{type: heightmap, file: " + file + ", resolution: 0.1" + extra + "}"));
    };
  };
  expectInputError(load("missing.csv"), {"missing.csv", key, "scenario.yaml:2"});
  dir.write("ragged.csv", "0,1,2\n3,4\n");
  expectInputError(load("ragged.csv"), {"ragged.csv:2", key, "2 values"});
  dir.write("text.csv", "0,1\n2,high\n");
  expectInputError(load("text.csv"), {"text.csv:2", key, "'high'"});
  dir.write("nan.csv", "0,nan\n2,3\n");
  expectInputError(load("nan.csv"), {"nan.csv:1", key, "finite"});
  dir.write("empty_field.csv", "0,,1\n2,3,4\n");
  expectInputError(load("empty_field.csv"), {"empty_field.csv:1", key});
  dir.write("one_row.csv", "0,1,2\n");
  expectInputError(load("one_row.csv"), {"one_row.csv", key, "2×2"});
  dir.write("empty.csv", "");
  expectInputError(load("empty.csv"), {"empty.csv", key});

  std::string truncated = "P5\n4 4\n255\n";
  truncated += std::string(10, '\x05');
  dir.write("truncated.pgm", truncated);
  expectInputError(load("truncated.pgm", ", scale: 0.01"), {"truncated.pgm", key, "truncated"});
  dir.write("truncated_ascii.pgm", "P2\n3 3\n255\n1 2 3\n4 5\n");
  expectInputError(load("truncated_ascii.pgm", ", scale: 0.01"), {"truncated_ascii.pgm:5", key, "truncated"});
  dir.write("bad_header.pgm", "P5\n3 x\n255\n");
  expectInputError(load("bad_header.pgm", ", scale: 0.01"), {"bad_header.pgm:2", key, "'x'"});
  dir.write("bad_magic.pgm", "P6\n3 3\n255\n");
  expectInputError(load("bad_magic.pgm", ", scale: 0.01"), {"bad_magic.pgm:1", key, "P2"});
  dir.write("too_bright.pgm", "P2\n2 2\n100\n1 2 3 200\n");
  expectInputError(load("too_bright.pgm", ", scale: 0.01"), {"too_bright.pgm:4", key, "maxval"});
  dir.write("good.pgm", "P2\n2 2\n100\n1 2 3 4\n");
  expectInputError(load("good.pgm"), {"environment.terrain", "scale"});
  expectInputError(load(".", ""), {key});
}

// ---------------------------------------------------------------------------
// The registry and key validation.

TEST(TerrainRegistry, ListsTheBuiltInTypes) {
  const std::vector<std::string> expected{"flat", "slope", "step", "stairs", "gap", "rough", "heightmap"};
  const std::vector<std::string> types = terrainTypes();
  ASSERT_GE(types.size(), expected.size());
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), types.begin()));
}

TEST(TerrainRegistry, BuildsEachTypeFromItsKeys) {
  EXPECT_EQ(makeTerrain(terrainNode("{type: flat}"))->height(1, 2), 0.0);
  EXPECT_EQ(makeTerrain(terrainNode("{type: flat, height: 0.2}"))->height(1, 2), 0.2);
  EXPECT_DOUBLE_EQ(makeTerrain(terrainNode("{type: slope, x: 0.5, grade: 0.1}"))->height(1.5, 0), 0.1);
  EXPECT_EQ(makeTerrain(terrainNode("{type: step, x: 0.5, height: 0.1}"))->height(1.0, 0), 0.1);
  const auto stairs = makeTerrain(terrainNode("{type: stairs, x: 0, rise: 0.1, run: 0.3, steps: 3}"));
  EXPECT_NEAR(stairs->height(9, 0), 0.3, 1e-15);
  EXPECT_FALSE(makeTerrain(terrainNode("{type: gap, x: 0.5, width: 0.2}"))->footholdAllowed(0.6, 0));
  const auto rough = makeTerrain(terrainNode("{type: rough, amplitude: 0.02, wavelength: 0.5, seed: 3}"));
  EXPECT_EQ(rough->height(0.1, 0.2), RoughTerrain(0.02, 0.5, 3u).height(0.1, 0.2));
  const auto default_seed = makeTerrain(terrainNode("{type: rough, amplitude: 0.02, wavelength: 0.5}"));
  EXPECT_EQ(default_seed->height(0.1, 0.2), RoughTerrain(0.02, 0.5, 1u).height(0.1, 0.2));
  EXPECT_EQ(makeFlatTerrain(0.0)->type(), "flat");
  for (const std::string& type : terrainTypes()) EXPECT_FALSE(type.empty());
}

TEST(TerrainRegistry, RejectsBadTerrainNodes) {
  const auto make = [](const std::string& yaml) { return [yaml] { makeTerrain(terrainNode(yaml)); }; };
  expectInputError(make("{type: lava}"), {"environment.terrain.type", "lava", "flat", "heightmap"});
  expectInputError(make("{height: 0.1}"), {"environment.terrain.type", "missing"});
  expectInputError(make("{type: flat, hieght: 0.1}"), {"environment.terrain.hieght", "unknown key"});
  expectInputError(make("{type: step, x: 0.5}"), {"environment.terrain.height", "missing"});
  expectInputError(make("{type: step, x: 0.5, height: .nan}"), {"environment.terrain.height", "finite"});
  expectInputError(make("{type: slope, grade: 0.1}"), {"environment.terrain.x"});
  const auto stairs = [&](const std::string& run, const std::string& steps) {
    return make("{type: stairs, x: 0, rise: 0.1, run: " + run + ", steps: " + steps + "}");
  };
  expectInputError(stairs("0.3", "2.5"), {"environment.terrain.steps", "whole"});
  expectInputError(stairs("0.3", "0"), {"environment.terrain.steps"});
  expectInputError(stairs("-0.3", "2"), {"environment.terrain.run", "positive"});
  expectInputError(stairs("0.001", "2"), {"environment.terrain.run", "smoothing"});
  expectInputError(make("{type: gap, x: 0, width: 0}"), {"environment.terrain.width", "positive"});
  expectInputError(make("{type: rough, amplitude: 0.1, wavelength: 0}"), {"environment.terrain.wavelength"});
  expectInputError(make("{type: rough, amplitude: -0.1, wavelength: 1}"), {"environment.terrain.amplitude"});
  expectInputError(make("{type: rough, amplitude: 0.1, wavelength: 1, seed: -2}"), {"environment.terrain.seed"});
  expectInputError(make("{type: heightmap, file: a.csv, resolution: 0}"), {"environment.terrain.resolution"});
  expectInputError(make("{type: heightmap, file: a.csv, resolution: 0.1, origin: [1]}"),
                   {"environment.terrain.origin"});
  expectInputError(make("{type: heightmap, resolution: 0.1}"), {"environment.terrain.file", "missing"});
  expectInputError(make("flat"), {"environment.terrain", "mapping"});
}

TEST(TerrainRegistry, AcceptsNewTypes) {
  // The registry is global: register once even when the test is repeated.
  const std::vector<std::string> before = terrainTypes();
  if (std::find(before.begin(), before.end(), "test_plateau") == before.end()) {
    registerTerrain("test_plateau", [](const ConfigNode& node) -> std::unique_ptr<Terrain> {
      node.allowOnly({"type"});
      return std::make_unique<FlatTerrain>(1.0);
    });
  }
  EXPECT_EQ(makeTerrain(terrainNode("{type: test_plateau}"))->height(0, 0), 1.0);
  const std::vector<std::string> after = terrainTypes();
  EXPECT_NE(std::find(after.begin(), after.end(), "test_plateau"), after.end());
  EXPECT_THROW(registerTerrain("test_plateau", &FlatTerrain::fromConfig), std::logic_error);
  EXPECT_THROW(registerTerrain("flat", &FlatTerrain::fromConfig), std::logic_error);
}

// ---------------------------------------------------------------------------
// No-go regions.

TEST(NoGoRegion, CircleContainsAndDistance) {
  const NoGoRegion circle = NoGoRegion::circle({1.0, 2.0}, 0.5);
  EXPECT_TRUE(circle.contains(1.0, 2.0));
  EXPECT_TRUE(circle.contains(1.4, 2.0));
  EXPECT_FALSE(circle.contains(1.6, 2.0));
  EXPECT_DOUBLE_EQ(circle.distance(1.0, 2.0), -0.5);
  EXPECT_DOUBLE_EQ(circle.distance(1.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(circle.distance(4.0, 6.0), 4.5);
  EXPECT_TRUE(circle.lowerCorner().isApprox(Eigen::Vector2d(0.5, 1.5)));
  EXPECT_THROW(NoGoRegion::circle({0, 0}, 0.0), std::invalid_argument);
}

TEST(NoGoRegion, PolygonContainsAndSignedDistance) {
  // An L shape (concave), clockwise, to check orientation does not matter.
  const NoGoRegion l_shape = NoGoRegion::polygon({{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}});
  EXPECT_TRUE(l_shape.contains(0.5, 0.5));
  EXPECT_TRUE(l_shape.contains(0.5, 1.5));
  EXPECT_TRUE(l_shape.contains(1.5, 0.5));
  EXPECT_FALSE(l_shape.contains(1.5, 1.5));  // the notch
  EXPECT_FALSE(l_shape.contains(-0.1, 0.5));
  EXPECT_NEAR(l_shape.distance(0.5, 0.5), -0.5, 1e-15);
  EXPECT_NEAR(l_shape.distance(0.2, 1.5), -0.2, 1e-15);
  EXPECT_NEAR(l_shape.distance(1.5, 1.5), 0.5, 1e-15);
  EXPECT_NEAR(l_shape.distance(3.0, 2.0), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(l_shape.distance(1.0, 1.5), 0.0, 1e-15);
  EXPECT_TRUE(l_shape.contains(1.0, 1.5));  // the boundary counts as inside
  EXPECT_TRUE(l_shape.upperCorner().isApprox(Eigen::Vector2d(2.0, 2.0)));
  // Signed distance is continuous across the boundary and 1-Lipschitz.
  std::mt19937 generator(9);
  for (int k = 0; k < 200; ++k) {
    const double x = uniform(generator, -1.0, 3.0);
    const double y = uniform(generator, -1.0, 3.0);
    const double d = 1e-7;
    EXPECT_LE(std::abs(l_shape.distance(x + d, y) - l_shape.distance(x, y)), d * (1 + 1e-6));
  }
  EXPECT_THROW(NoGoRegion::polygon({{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(NoGoRegion::polygon({{0, 0}, {2, 2}, {2, 0}, {0, 1}}), std::invalid_argument);  // a bow tie
}

TEST(NoGoRegion, LoadsFromTheEnvironment) {
  const ConfigNode environment = ConfigNode::loadString(
      "environment:\n"
      "  no_go:\n"
      "    - {circle: [1.0, 0.0, 0.2]}\n"
      "    - {polygon: [[2, -1], [3, -1], [3, 1], [2, 1]]}\n",
      "scenario.yaml")["environment"];
  const std::vector<NoGoRegion> regions = loadNoGoRegions(environment);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].shape(), NoGoRegion::Shape::circle);
  EXPECT_EQ(regions[1].shape(), NoGoRegion::Shape::polygon);
  EXPECT_TRUE(regions[0].contains(1.1, 0.0));
  EXPECT_TRUE(regions[1].contains(2.5, 0.5));
  EXPECT_NEAR(regions[1].distance(2.5, 0.0), -0.5, 1e-15);

  const ConfigNode none = ConfigNode::loadString("environment: {friction: 0.5}\n", "scenario.yaml")["environment"];
  EXPECT_TRUE(loadNoGoRegions(none).empty());
}

TEST(NoGoRegion, RejectsBadEntries) {
  const auto load = [](const std::string& list) {
    return [list] {
      loadNoGoRegions(ConfigNode::loadString("environment:\n  no_go: " + list + "\n", "scenario.yaml")["environment"]);
    };
  };
  expectInputError(load("[{circle: [0, 0, -1]}]"), {"scenario.yaml:2", "environment.no_go[0].circle[2]", "positive"});
  expectInputError(load("[{circle: [0, 0]}]"), {"environment.no_go[0].circle", "3 numbers"});
  expectInputError(load("[{polygon: [[0, 0], [1, 0]]}]"), {"environment.no_go[0].polygon", "3 vertices"});
  expectInputError(load("[{polygon: [[0, 0], [2, 2], [2, 0], [0, 1]]}]"), {"environment.no_go[0].polygon", "cross"});
  expectInputError(load("[{polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}]"), {"environment.no_go[0].polygon", "cross"});
  expectInputError(load("[{polygon: [[0, 0], [1, 0], [2, 0]]}]"), {"environment.no_go[0].polygon", "area"});
  expectInputError(load("[{polygon: [[0, 0], [1, 0, 3], [2, 1]]}]"), {"environment.no_go[0].polygon[1]"});
  expectInputError(load("[{circle: [0, 0, 1], polygon: [[0, 0], [1, 0], [1, 1]]}]"),
                   {"environment.no_go[0]", "exactly one"});
  expectInputError(load("[{square: [0, 0, 1]}]"), {"environment.no_go[0].square", "unknown key"});
  expectInputError(load("{circle: [0, 0, 1]}"), {"environment.no_go", "list"});
}

}  // namespace
}  // namespace kleg
