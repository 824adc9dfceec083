// The swing terrain h̄: equal to the ground on flat ground, at least the
// ground over its disc on the stairs example, the height of the edges over a
// gap, and exact derivatives against central differences near stair edges.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/swing_terrain.h"
#include "support/highest_ground.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "docs/doc_reading.h"

namespace kleg {
namespace {

using test::highestWithin;

/// The terrain of examples/`name`.
std::unique_ptr<Terrain> exampleTerrain(const std::string& name) {
  const ConfigNode root = ConfigNode::loadFile(std::string(KLEG_EXAMPLES_DIR) + "/" + name);
  return makeTerrain(root["environment"]["terrain"]);
}

/// A box of `half` [m] around (x, y).
Eigen::AlignedBox2d around(double x, double y, double half) {
  return {Eigen::Vector2d(x - half, y - half), Eigen::Vector2d(x + half, y + half)};
}

// examples/stairs.yaml: three 7 cm steps, 35 cm deep, edges at x = 0.4, 0.75, 1.1.
constexpr double kEdges[] = {0.4, 0.75, 1.1};

TEST(SwingTerrain, EqualsTheGroundOnFlatGround) {
  for (const double level : {0.0, 0.37}) {
    const FlatTerrain flat(level);
    const SwingTerrain swing(flat, 0.06, around(0.2, -0.1, 0.3));
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-0.3, 0.7);  // inside and beyond the region
    for (int k = 0; k < 200; ++k) {
      const double x = coordinate(random), y = coordinate(random);
      EXPECT_NEAR(swing.height(x, y), level, 1e-12);
      EXPECT_LT(swing.gradient(x, y).norm(), 1e-9);
      EXPECT_LT(swing.hessian(x, y).norm(), 1e-6);
    }
  }
}

/// Level ground that does not say so: the swing terrain samples it.
class UnannouncedLevel : public FlatTerrain {
 public:
  using FlatTerrain::FlatTerrain;
  bool hasConstantNormal() const override { return false; }
};

TEST(SwingTerrain, LevelGroundGivesTheSampledNodesWithoutSampling) {
  for (const double level : {0.0, -0.21}) {
    const Eigen::AlignedBox2d region = around(0.4, 0.1, 0.45);
    const SwingTerrain level_ground(FlatTerrain(level), 0.05, region);
    const SwingTerrain sampled(UnannouncedLevel(level), 0.05, region);
    ASSERT_EQ(level_ground.spacing(), sampled.spacing());
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-0.3, 1.1);  // inside and beyond the region
    for (int k = 0; k < 500; ++k) {
      const double x = coordinate(random), y = coordinate(random);
      ASSERT_EQ(level_ground.height(x, y), sampled.height(x, y)) << x << " " << y;
      ASSERT_EQ(level_ground.gradient(x, y), sampled.gradient(x, y)) << x << " " << y;
      ASSERT_EQ(level_ground.hessian(x, y), sampled.hessian(x, y)) << x << " " << y;
    }
  }
}

TEST(SwingTerrain, IsAtLeastTheStairsOverItsDisc) {
  const auto stairs = exampleTerrain("stairs.yaml");
  std::mt19937 random(7);
  for (const double radius : {0.0, 0.02, 0.05}) {
    const SwingTerrain swing(*stairs, radius, {Eigen::Vector2d(0.25, -0.1), Eigen::Vector2d(1.25, 0.1)});
    std::uniform_real_distribution<double> offset(-radius - 0.03, radius + 0.03), across(-0.1, 0.1);
    for (int k = 0; k < 60; ++k) {
      // Points within the disc's reach of an edge, where h̄ and h differ.
      const double x = kEdges[k % 3] + offset(random), y = across(random);
      EXPECT_GE(swing.height(x, y), highestWithin(*stairs, x, y, radius) - 1e-12) << "r " << radius << " at " << x;
    }
    // On a tread farther than the disc and the smoothing from every edge, h̄ is the tread.
    EXPECT_NEAR(swing.height(0.575, 0.0), 0.07, 1e-12);
    EXPECT_NEAR(swing.height(0.3, 0.0), 0.0, 1e-12);
  }
  // The disc reaches the edge from below: h̄ rises to the step within r + 3√2 δ + 2δ.
  const SwingTerrain swing(*stairs, 0.05, {Eigen::Vector2d(0.25, -0.1), Eigen::Vector2d(0.6, 0.1)});
  EXPECT_NEAR(swing.height(0.4 - 0.05, 0.0), 0.07, 1e-12);
  EXPECT_NEAR(swing.height(0.4 - 0.05 - 3.0 * std::sqrt(2.0) * 0.005 - 2.0 * 0.005 - 0.006, 0.0), 0.0, 1e-12);
}

/// A straight segment from a to b (both at h̄) over the stairs; returns how
/// far the ground within `foot` [m] of the segment rises above it at worst.
double worstCut(const Terrain& terrain, const SwingTerrain& swing, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b, double foot) {
  const double za = swing.height(a.x(), a.y()), zb = swing.height(b.x(), b.y());
  double worst = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 400; ++k) {
    const double t = k / 400.0;
    const Eigen::Vector2d q = a + t * (b - a);
    worst = std::max(worst, highestWithin(terrain, q.x(), q.y(), foot) - ((1.0 - t) * za + t * zb));
  }
  return worst;
}

TEST(SwingTerrain, SegmentsBetweenKnotsStayAboveTheStairs) {
  // Every point of a segment of length L ≤ 2(r − ρ) lies within L/2 of one
  // end, so the ground under a foot of radius ρ there is below that end's h̄.
  // Between two ends on the same level the segment clears it; where the two
  // h̄ differ, the nearer end may be the higher one and the segment then
  // passes at most half their difference lower (docs/model.md).
  const auto stairs = exampleTerrain("stairs.yaml");
  std::mt19937 random(11);
  for (const double foot : {0.0, 0.01}) {
    for (const double step : {0.02, 0.05, 0.1}) {
      const double radius = swingDiscRadius(foot, step);
      const SwingTerrain swing(*stairs, radius, {Eigen::Vector2d(0.1, -0.2), Eigen::Vector2d(1.4, 0.2)});
      std::uniform_real_distribution<double> near(-0.12, 0.12), angle(0.0, 2.0 * M_PI), length(0.2 * step, step);
      for (int k = 0; k < 30; ++k) {
        const Eigen::Vector2d a(kEdges[k % 3] + near(random), 0.3 * near(random));
        const double phi = angle(random);
        const Eigen::Vector2d b = a + length(random) * Eigen::Vector2d(std::cos(phi), std::sin(phi));
        const double difference = std::abs(swing.height(a.x(), a.y()) - swing.height(b.x(), b.y()));
        const double cut = worstCut(*stairs, swing, a, b, foot);
        EXPECT_LE(cut, 0.5 * difference + 1e-9) << "foot " << foot << " step " << step << " from " << a.transpose()
                                                 << " to " << b.transpose();
        if (difference < 1e-9) {
          EXPECT_LE(cut, 1e-9);
        }
      }
    }
  }
}

/// A trench: flat at 0, −1 m deep and refused for footholds over 0.5 ≤ x ≤ 0.8,
/// as a gap whose ground the terrain gives.
class Trench : public FlatTerrain {
 public:
  Trench() : FlatTerrain(0.0) {}
  std::string type() const override { return "trench"; }
  double height(double x, double) const override { return inside(x) ? -1.0 : 0.0; }
  bool footholdAllowed(double x, double) const override { return !inside(x); }
  bool refusesFootholds() const override { return true; }

 private:
  static bool inside(double x) { return x >= 0.5 && x <= 0.8; }
};

TEST(SwingTerrain, IsTheHeightOfTheEdgesOverAGap) {
  // examples/gap_wide.yaml: no foothold from x = 0.7 to 1.15, the ground at 0.
  const auto gap = exampleTerrain("gap_wide.yaml");
  const SwingTerrain over_gap(*gap, 0.04, {Eigen::Vector2d(0.5, -0.2), Eigen::Vector2d(1.4, 0.2)});
  for (double x = 0.5; x <= 1.4; x += 0.01) EXPECT_NEAR(over_gap.height(x, 0.05), 0.0, 1e-12) << x;
  // A gap whose own ground lies deep below its edges is bridged at their height.
  const Trench trench;
  const SwingTerrain over_trench(trench, 0.04, {Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(1.0, 0.2)});
  for (double x = 0.3; x <= 1.0; x += 0.01) {
    EXPECT_NEAR(over_trench.height(x, 0.0), 0.0, 1e-12) << x;
    EXPECT_LT(over_trench.gradient(x, 0.0).norm(), 1e-9) << x;
  }
}

TEST(SwingTerrain, DerivativesMatchCentralDifferences) {
  const auto stairs = exampleTerrain("stairs.yaml");
  const auto rough = exampleTerrain("rough.yaml");
  std::mt19937 random(5);
  for (const Terrain* terrain : {stairs.get(), rough.get()}) {
    const SwingTerrain swing(*terrain, 0.04, {Eigen::Vector2d(0.2, -0.3), Eigen::Vector2d(1.3, 0.3)});
    std::uniform_real_distribution<double> near(-0.08, 0.08), across(-0.35, 0.35);
    const double h = 1e-6;
    for (int k = 0; k < 300; ++k) {
      // Near the stair edges, where h̄ bends, and beyond the region's border.
      const double x = kEdges[k % 3] + near(random) + (k % 10 == 0 ? 0.25 : 0.0), y = across(random);
      const Eigen::Vector2d g = swing.gradient(x, y);
      const Eigen::Matrix2d H = swing.hessian(x, y);
      const Eigen::Vector2d fd_g((swing.height(x + h, y) - swing.height(x - h, y)) / (2 * h),
                                 (swing.height(x, y + h) - swing.height(x, y - h)) / (2 * h));
      Eigen::Matrix2d fd_H;
      fd_H.col(0) = (swing.gradient(x + h, y) - swing.gradient(x - h, y)) / (2 * h);
      fd_H.col(1) = (swing.gradient(x, y + h) - swing.gradient(x, y - h)) / (2 * h);
      EXPECT_LE((g - fd_g).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + g.cwiseAbs().maxCoeff())) << x << " " << y;
      EXPECT_LE((H - fd_H).cwiseAbs().maxCoeff(), 1e-4 * (1.0 + H.cwiseAbs().maxCoeff())) << x << " " << y;
      EXPECT_DOUBLE_EQ(H(0, 1), H(1, 0));
    }
  }
  // The stairs bend h̄ where the disc meets an edge: the test saw curvature.
  const SwingTerrain swing(*stairs, 0.04, {Eigen::Vector2d(0.2, -0.1), Eigen::Vector2d(0.6, 0.1)});
  double largest = 0.0;
  for (double x = 0.3; x < 0.4; x += 0.001) largest = std::max(largest, std::abs(swing.hessian(x, 0.0)(0, 0)));
  EXPECT_GT(largest, 100.0);
}

TEST(SwingTerrain, ALargeRegionIsSampledMoreCoarselyWithinItsBound) {
  const auto stairs = exampleTerrain("stairs.yaml");
  const auto start = std::chrono::steady_clock::now();
  const SwingTerrain swing(*stairs, 0.05, around(0.0, 0.0, 20.0));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(swing.spacing(), kSwingTerrainSpacing);
  const double side = 40.0 / swing.spacing();
  EXPECT_LE(side * side, kSwingTerrainNodes);
  EXPECT_LT(seconds, 5.0);
  // Still at least the ground on its disc.
  for (const double x : {0.38, 0.74, 1.09, 1.5})
    EXPECT_GE(swing.height(x, 0.0), highestWithin(*stairs, x, 0.0, 0.05) - 1e-12) << x;
}

TEST(SwingTerrain, RefusesANegativeRadiusAndAnEmptyOrInfiniteRegion) {
  const FlatTerrain flat;
  EXPECT_THROW(SwingTerrain(flat, -0.01, around(0, 0, 1)), std::invalid_argument);
  EXPECT_THROW(SwingTerrain(flat, std::nan(""), around(0, 0, 1)), std::invalid_argument);
  EXPECT_THROW(SwingTerrain(flat, 0.05, Eigen::AlignedBox2d()), std::invalid_argument);
  EXPECT_THROW(SwingTerrain(flat, 0.05, around(0, 0, std::numeric_limits<double>::infinity())), std::invalid_argument);
  const SwingTerrain swing(flat, 0.05, around(0, 0, 1));
  EXPECT_TRUE(std::isnan(swing.height(std::nan(""), 0.0)));
  EXPECT_NEAR(swing.height(1e300, -1e300), 0.0, 1e-12);
}

TEST(SwingTerrain, TheModelDocsStateItsConstants) {
  std::string text;  // the section's prose, its lines joined by single spaces
  for (const std::string& line : test::section(test::readDoc("docs/model.md"), "## The swing terrain")) {
    std::istringstream words(line);
    for (std::string word; words >> word;) text += word + " ";
  }
  const auto says = [&](const std::string& words) {
    EXPECT_NE(text.find(words), std::string::npos) << "docs/model.md, The swing terrain: no '" << words << "'";
  };
  says("δ = " + std::to_string(std::lround(1000 * kSwingTerrainSpacing)) + " mm");
  says("4δ = " + std::to_string(std::lround(100 * 4 * kSwingTerrainSpacing)) + " cm");
  says("R = r + 3√2 δ (r + " + std::to_string(std::lround(1000 * 3 * std::sqrt(2.0) * kSwingTerrainSpacing) / 10) + "." +
       std::to_string(std::lround(1000 * 3 * std::sqrt(2.0) * kSwingTerrainSpacing) % 10) + " cm)");
  EXPECT_EQ(kSwingTerrainNodes, 1 << 16);
  says("2¹⁶ samples");
  says(std::to_string(kSwingTerrainReach) + " spacings (" +
       std::to_string(std::lround(100 * kSwingTerrainReach * kSwingTerrainSpacing)) + " cm at 5 mm)");
}

}  // namespace
}  // namespace kleg
