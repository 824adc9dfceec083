// The level pieces a simulator builds its ground from: the planner's own
// heights on every tread and its edges where the terrain puts them, for
// flat ground, a step and stairs (up and down); none for terrain that is
// more than level pieces.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/gap_terrain.h"
#include "kleg/core/terrain/level_pieces.h"
#include "kleg/core/terrain/slope_terrain.h"
#include "kleg/core/terrain/smooth_edge.h"
#include "kleg/core/terrain/stairs_terrain.h"
#include "kleg/core/terrain/step_terrain.h"

namespace kleg {
namespace {

/// Outside the smoothing band of every edge, the pieces give the terrain's
/// height exactly; the band is centred on each edge.
void expectSameGround(const Terrain& terrain, double from, double to) {
  const std::optional<LevelPieces> pieces = levelPiecesOf(terrain);
  ASSERT_TRUE(pieces) << terrain.type();
  ASSERT_EQ(pieces->heights.size(), pieces->edges.size() + 1);
  for (const double edge : pieces->edges) {
    const double half = 0.5 * kEdgeSmoothingWidth;
    EXPECT_EQ(pieces->height(edge - half), terrain.height(edge - half, 0.0)) << edge;
    EXPECT_EQ(pieces->height(edge + half), terrain.height(edge + half, 0.3)) << edge;
    // At the edge itself the smoothed height is half-way up.
    EXPECT_NEAR(terrain.height(edge, 0.0), 0.5 * (pieces->height(edge - half) + pieces->height(edge + half)), 1e-12);
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(from, to), y(-2.0, 2.0);
  for (int n = 0; n < 2000; ++n) {
    const double at = x(random);
    bool in_band = false;
    for (const double edge : pieces->edges) in_band |= std::abs(at - edge) < 0.5 * kEdgeSmoothingWidth;
    if (in_band) continue;
    ASSERT_NEAR(pieces->height(at), terrain.height(at, y(random)), 1e-12) << terrain.type() << " at x = " << at;
  }
}

TEST(LevelPieces, FlatGroundIsOnePieceAtItsHeight) {
  const FlatTerrain flat(0.12);
  expectSameGround(flat, -5.0, 5.0);
  EXPECT_TRUE(levelPiecesOf(flat)->edges.empty());
  EXPECT_EQ(levelPiecesOf(flat)->heights, std::vector<double>{0.12});
}

TEST(LevelPieces, AStepIsTwoPiecesAtItsEdge) {
  expectSameGround(StepTerrain(0.4, 0.08), -1.0, 2.0);
  expectSameGround(StepTerrain(0.4, -0.1), -1.0, 2.0);
  EXPECT_EQ(levelPiecesOf(StepTerrain(0.4, 0.08))->edges, std::vector<double>{0.4});
}

TEST(LevelPieces, StairsAreATreadPerStepAndTheLanding) {
  const StairsTerrain up(0.5, 0.05, 0.35, 3);
  expectSameGround(up, -1.0, 3.0);
  const LevelPieces pieces = *levelPiecesOf(up);
  EXPECT_EQ(pieces.edges.size(), 3u);
  EXPECT_NEAR(pieces.edges.back(), 0.5 + 2 * 0.35, 1e-12);
  EXPECT_NEAR(pieces.heights.back(), 0.15, 1e-12);
  expectSameGround(StairsTerrain(0.2, -0.04, 0.3, 5), -1.0, 3.0);
}

TEST(LevelPieces, OtherTerrainHasNone) {
  // A gap is level, but no foot may stand in it: a simulator's ground would
  // either hold the foot the planner refused or have a hole the planner did not.
  EXPECT_FALSE(levelPiecesOf(GapTerrain(0.5, 0.2)));
  EXPECT_FALSE(levelPiecesOf(SlopeTerrain(0.5, 0.2)));
}

}  // namespace
}  // namespace kleg
