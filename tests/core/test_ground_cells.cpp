/// The ground cells of the terrain pass: only the cells that meet the
/// oriented box are classified, so a walk costs the same ground whatever its
/// direction, and every point of the box lies in a classified cell.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/ground_cells.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/gap_terrain.h"
#include "kleg/core/terrain/slope_terrain.h"

namespace kleg::test {
namespace {

/// The scenario's default limits.
const FootholdLimits kLimits{PlannerSettings{}.max_foothold_slope, false, PlannerSettings{}.foot_clearance};

/// A 10 m × 1 m band from the origin along the direction `heading`.
OrientedBox band(double heading) {
  OrientedBox box;
  box.axis = {std::cos(heading), std::sin(heading)};
  box.lower = {-0.5, -0.5};
  box.upper = {9.5, 0.5};
  return box;
}

TEST(GroundCells, ADiagonalBandCostsAboutAsManyCellsAsOneAlongX) {
  const double along_x = GroundCells::countFor(band(0.0));
  EXPECT_NEAR(along_x, 400.0 * 40.0, 1.0);  // 10 m × 1 m in 2.5 cm cells
  for (const double heading : {0.3, M_PI / 4, 2.0, -M_PI / 2, M_PI}) {
    SCOPED_TRACE(heading);
    const double turned = GroundCells::countFor(band(heading));
    EXPECT_GE(turned, along_x * 0.99);
    // The cells that the band's edges cut add a strip about one cell wide.
    EXPECT_LE(turned, along_x * 1.12);
    // The bounding box of a diagonal band is far larger.
    const GroundBox bounds = band(heading).bounds();
    if (std::abs(std::sin(2.0 * heading)) > 0.5) {
      EXPECT_LT(turned, 0.3 * ((bounds.upper - bounds.lower) / kCellSize).prod());
    }
  }
}

TEST(GroundCells, EveryPointOfTheBoxIsInAClassifiedCellAndFarPointsAreNot) {
  const FlatTerrain flat;
  const OrientedBox box = band(M_PI / 4);
  const GroundCells cells(flat, {}, box, kLimits);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> s(box.lower.x(), box.upper.x()), t(box.lower.y(), box.upper.y());
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d p = box.world({s(random), t(random)});
    ASSERT_TRUE(cells.classified(cells.cellAt(p))) << p.transpose();
    EXPECT_TRUE(cells.footholdAllowed(cells.cellAt(p)));
  }
  // A cell whose centre is over a cell diagonal outside the box is not kept,
  // and it is no foothold.
  for (const Eigen::Vector2d& st : {Eigen::Vector2d(4.0, 1.0), Eigen::Vector2d(4.0, -1.0), Eigen::Vector2d(-1.0, 0.0)}) {
    const Eigen::Vector2i cell = cells.cellAt(box.world(st));
    EXPECT_FALSE(cells.classified(cell)) << st.transpose();
    EXPECT_FALSE(cells.footholdAllowed(cell));
  }
  EXPECT_FALSE(cells.anyFootholdRefused());  // cells outside the box are not counted
}

TEST(GroundCells, ATurnedBandSeesTheSameGround) {
  // A gap across a diagonal walk: refused cells where the gap is, footholds
  // elsewhere, exactly as the terrain says at each cell centre.
  const GapTerrain gap(3.0, 0.3);
  const OrientedBox box = band(0.6);
  const GroundCells cells(gap, {}, box, kLimits);
  EXPECT_TRUE(cells.anyFootholdRefused());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> s(box.lower.x(), box.upper.x()), t(box.lower.y(), box.upper.y());
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2i cell = cells.cellAt(box.world({s(random), t(random)}));
    const Eigen::Vector2d c = cells.center(cell);
    if (std::abs(c.x() - 3.0) > 0.05 && std::abs(c.x() - 3.3) > 0.05) {
      EXPECT_EQ(cells.footholdAllowed(cell), gap.footholdAllowed(c.x(), c.y())) << c.transpose();
    }
  }
}

TEST(GroundCells, AnAreaNoGridCanHoldCountsAsInfinite) {
  OrientedBox far;
  far.upper = {1e300, 0.5};
  EXPECT_TRUE(std::isinf(GroundCells::countFor(far)));
  far.axis = {std::nan(""), 0.0};
  EXPECT_TRUE(std::isinf(GroundCells::countFor(far)));
}

/// A refused reach names each limit that refuses its cells, how many, and
/// the value nearest the limit.
TEST(GroundCells, ARefusedReachSaysWhichLimitRefusesItsCellsAndByHowMuch) {
  // A 0.2 m × 0.1 m reach (half ranges 0.1, 0.05): 8 × 4 cells of 2.5 cm.
  const Eigen::Vector2d half(0.1, 0.05);
  const GapTerrain gap(1.0, 1.0);
  const GroundCells over_gap(gap, {}, band(0.0), kLimits);
  const std::vector<Eigen::Vector2i> in_gap = over_gap.cellsWithin({1.5, 0.0}, 0.0, half);
  EXPECT_EQ(in_gap.size(), 32u);
  EXPECT_EQ(over_gap.whyRefused(in_gap), "of its 32 cells, 32 lie over a gap");

  const SlopeTerrain slope(0.5, 0.8);  // steeper than the 0.5 allowed
  const GroundCells steep(slope, {}, band(0.0), kLimits);
  EXPECT_EQ(steep.whyRefused(steep.cellsWithin({2.0, 0.0}, 0.3, half)),
            "of its 32 cells, 32 are steeper than planner.max_foothold_slope 0.5 (the gentlest 0.8)");
  // Straddling the foot of the slope, only the four columns on it are refused.
  EXPECT_EQ(steep.whyRefused(steep.cellsWithin({0.5, 0.0}, 0.0, half)),
            "of its 32 cells, 16 are steeper than planner.max_foothold_slope 0.5 (the gentlest 0.8)");

  const FlatTerrain flat;
  const FootholdLimits far{kLimits.max_slope, false, 0.4};
  const GroundCells near_region(flat, {NoGoRegion::circle({3.0, 0.5}, 0.2)}, band(0.0), far);
  // Four cells, centred (3 ± 0.0125, 0.2 ± 0.0125): the farthest from the
  // circle is √(0.0125² + 0.3125²) − 0.2 = 0.11275 m away.
  EXPECT_EQ(near_region.whyRefused(near_region.cellsWithin({3.0, 0.2}, 0.0, {0.02, 0.02})),
            "of its 4 cells, 4 are within planner.foot_clearance 0.4 m of a no-go region (the farthest 0.113 m)");
}

}  // namespace
}  // namespace kleg::test
