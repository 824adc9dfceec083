// The terrain pass's guess of a swing foot: on the stairs and gap examples'
// terrains the window's knots clear the ground within h̄'s disc by the
// clearance, the other free knots lie above it, the ends stay the footholds,
// and the heights are those of least acceleration, held a margin inside
// their bounds.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/core/terrain_pass/swing_guess.h"
#include "support/highest_ground.h"

namespace kleg {
namespace {

using test::highestWithin;

using Eigen::Vector3d;

std::unique_ptr<Terrain> exampleTerrain(const std::string& name) {
  const ConfigNode root = ConfigNode::loadFile(std::string(KLEG_EXAMPLES_DIR) + "/" + name);
  return makeTerrain(root["environment"]["terrain"]);
}

Vector3d onGround(const Terrain& terrain, double x, double y) { return {x, y, terrain.height(x, y)}; }

/// Checks one guess against the rules of docs/model.md and returns it.
SwingGuess checkedGuess(const Terrain& terrain, const SwingGuessRequest& request) {
  const SwingGuess guess = swingGuess(terrain, request);
  const int n = request.intervals;
  EXPECT_EQ(guess.knots.size(), static_cast<std::size_t>(n + 1));
  if (request.lift) {
    EXPECT_EQ(guess.knots.front(), *request.lift);
  }
  if (request.touch) {
    EXPECT_EQ(guess.knots.back(), *request.touch);
  }
  for (int k = 0; k <= n; ++k) {
    if ((k == 0 && request.lift) || (k == n && request.touch)) continue;
    const Vector3d& p = guess.knots[static_cast<std::size_t>(k)];
    const double ground = highestWithin(terrain, p.x(), p.y(), guess.radius);
    const double wanted = inClearanceWindow(k, n) ? request.clearance : 0.0;
    EXPECT_GE(p.z() - ground, wanted - 1e-12) << "knot " << k << " of " << n << " at " << p.transpose();
  }
  return guess;
}

TEST(SwingGuess, TheWindowIsTheKnotsAtLeastATenthOfTheRunFromBothEnds) {
  EXPECT_FALSE(inClearanceWindow(0, 5));
  EXPECT_TRUE(inClearanceWindow(1, 5));
  EXPECT_TRUE(inClearanceWindow(4, 5));
  EXPECT_FALSE(inClearanceWindow(5, 5));
  EXPECT_FALSE(inClearanceWindow(1, 20));  // ⌈0.1 · 20⌉ = 2
  EXPECT_TRUE(inClearanceWindow(2, 20));
  EXPECT_TRUE(inClearanceWindow(18, 20));
  EXPECT_FALSE(inClearanceWindow(19, 20));
  EXPECT_FALSE(inClearanceWindow(2, 21));  // ⌈2.1⌉ = 3
  EXPECT_FALSE(inClearanceWindow(0, 1));
  EXPECT_FALSE(inClearanceWindow(1, 1));
}

TEST(SwingGuess, OnFlatGroundTheFootRisesSmoothlyOverTheClearanceAndUnderTheBox) {
  const FlatTerrain flat(0.1);
  const SwingGuessRequest free_top{Vector3d(0, 0, 0.1), Vector3d(0.3, 0.05, 0.1), 20, 0.03, 0.0, {}, {}};
  const SwingGuess guess = checkedGuess(flat, free_top);
  for (int k = 1; k < 20; ++k) {
    const Vector3d& p = guess.knots[static_cast<std::size_t>(k)];
    // Straight across, in order, with the minimum-jerk spacing (the middle step the longest).
    EXPECT_NEAR(p.y(), p.x() / 6.0, 1e-12);
    EXPECT_GT(p.x(), guess.knots[static_cast<std::size_t>(k - 1)].x());
    // Up to the middle and down again, symmetric.
    EXPECT_NEAR(p.z(), guess.knots[static_cast<std::size_t>(20 - k)].z(), 1e-12) << k;
    if (k <= 10) {
      EXPECT_GT(p.z(), guess.knots[static_cast<std::size_t>(k - 1)].z()) << k;
    }
  }
  // The window's first knot (⌈0.1 · 20⌉ = 2) holds the foot up, the margin inside.
  EXPECT_NEAR(guess.knots[2].z(), 0.13 + kSwingGuessMargin, 1e-12);
  const double middle = guess.knots[10].x() - guess.knots[9].x();
  EXPECT_NEAR(guess.radius, 0.5 * std::hypot(middle, middle / 6.0), 1e-12);
  EXPECT_GT(middle, guess.knots[1].x() - guess.knots[0].x());
  EXPECT_GT(guess.knots[10].z(), 0.16);

  // A box 5 cm above the ground at every knot caps the rise.
  SwingGuessRequest capped = free_top;
  capped.lowest.assign(21, 0.0);
  capped.highest.assign(21, 0.15);
  const SwingGuess low = checkedGuess(flat, capped);
  for (const Vector3d& p : low.knots) EXPECT_LE(p.z(), 0.15 - kSwingGuessMargin + 1e-12);
  EXPECT_NEAR(low.knots[10].z(), 0.15 - kSwingGuessMargin, 1e-12);
  capped.highest.pop_back();
  EXPECT_THROW(swingGuess(flat, capped), std::invalid_argument);
}

TEST(SwingGuess, ClearsTheStairsEdges) {
  // examples/stairs.yaml: edges at x = 0.4, 0.75, 1.1, 7 cm each.
  const auto stairs = exampleTerrain("stairs.yaml");
  const double lifts[][2] = {{0.25, 0.55}, {0.3, 0.85}, {0.6, 0.95}, {1.2, 0.9}, {0.5, 0.3}};  // up, two up, down
  for (const auto& ends : lifts)
    for (const int n : {1, 2, 5, 12, 20})
      for (const double foot : {0.0, 0.02}) {
        const Vector3d lift = onGround(*stairs, ends[0], 0.2), touch = onGround(*stairs, ends[1], 0.18);
        const SwingGuess guess = checkedGuess(*stairs, {lift, touch, n, 0.03, foot, {}, {}});
        EXPECT_NEAR(guess.radius,
                    foot + 0.5 * (guess.knots[static_cast<std::size_t>(n / 2 + (n % 2))] -
                                  guess.knots[static_cast<std::size_t>(n / 2 + (n % 2) - 1)])
                                     .head<2>()
                                     .norm(),
                    1e-12);
      }
}

TEST(SwingGuess, AFreeEndStaysOverTheOneFoothold) {
  const auto stairs = exampleTerrain("stairs.yaml");
  const Vector3d touch = onGround(*stairs, 0.41, 0.0);  // just past the first edge
  const SwingGuess before = checkedGuess(*stairs, {std::nullopt, touch, 6, 0.03, 0.01, {}, {}});
  const SwingGuess after = checkedGuess(*stairs, {touch, std::nullopt, 6, 0.03, 0.01, {}, {}});
  for (const SwingGuess* guess : {&before, &after})
    for (const Vector3d& p : guess->knots) EXPECT_EQ(p.head<2>(), touch.head<2>());
  // The free end is a variable: above h̄ (the tread it stands over, checked),
  // the window's knot next to the foothold held at the clearance, and the
  // two runs mirror each other.
  EXPECT_NEAR(before.knots[5].z(), 0.1 + kSwingGuessMargin, 1e-9);
  EXPECT_GT(before.knots.front().z(), 0.1 + kSwingGuessMargin);
  for (int k = 0; k <= 6; ++k)
    EXPECT_NEAR(before.knots[static_cast<std::size_t>(k)].z(), after.knots[static_cast<std::size_t>(6 - k)].z(), 1e-12);
  EXPECT_DOUBLE_EQ(before.radius, 0.01);
}

TEST(SwingGuess, CrossesTheGapsAtTheirEdgesHeight) {
  // gap.yaml: no foothold from x = 0.45 to 0.65; gap_wide.yaml: from 0.7 to 1.15.
  const struct {
    const char* name;
    double lift, touch;
  } crossings[] = {{"gap.yaml", 0.35, 0.75}, {"gap_wide.yaml", 0.6, 1.25}};
  for (const auto& [name, from, to] : crossings) {
    const auto gap = exampleTerrain(name);
    const Vector3d lift = onGround(*gap, from, -0.2), touch = onGround(*gap, to, -0.2);
    ASSERT_TRUE(gap->footholdAllowed(lift.x(), lift.y()) && gap->footholdAllowed(touch.x(), touch.y()));
    for (const int n : {4, 10, 30}) {
      const SwingGuess guess = checkedGuess(*gap, {lift, touch, n, 0.03, 0.0, {}, {}});
      // h̄ over the gap is its edges' height, 0: the window's lowest knots
      // are held at the clearance, the margin above.
      double lowest = 1.0;
      for (int k = 1; k < n; ++k)
        if (inClearanceWindow(k, n)) lowest = std::min(lowest, guess.knots[static_cast<std::size_t>(k)].z());
      EXPECT_NEAR(lowest, 0.03 + kSwingGuessMargin, 1e-9) << name << ", " << n << " intervals";
    }
  }
}

TEST(SwingGuess, RefusesARunWithoutEndsOrIntervals) {
  const FlatTerrain flat;
  EXPECT_THROW(swingGuess(flat, {std::nullopt, std::nullopt, 4, 0.03, 0.0, {}, {}}), std::invalid_argument);
  EXPECT_THROW(swingGuess(flat, {Vector3d::Zero(), Vector3d::UnitX(), 0, 0.03, 0.0, {}, {}}), std::invalid_argument);
  EXPECT_THROW(swingGuess(flat, {Vector3d::Zero(), Vector3d::UnitX(), 3, -0.01, 0.0, {}, {}}), std::invalid_argument);
  // A one-interval run has no free knot: the guess is its two footholds.
  const SwingGuess one = swingGuess(flat, {Vector3d::Zero(), Vector3d::UnitX(), 1, 0.03, 0.0, {}, {}});
  ASSERT_EQ(one.knots.size(), 2u);
  EXPECT_EQ(one.knots[1], Vector3d::UnitX());
}

}  // namespace
}  // namespace kleg
