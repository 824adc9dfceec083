// The profile of least acceleration over floors and under ceilings (the
// height of the swing guess): its first-order conditions, checked against
// the cost written out knot by knot, and its bounds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "kleg/core/terrain_pass/least_acceleration_profile.h"

namespace kleg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Σ_{k=0..n} (z_{k+1} − 2 z_k + z_{k−1})² with z_{−1} = z_0 and z_{n+1} = z_n.
double acceleration(const std::vector<double>& z) {
  const int n = static_cast<int>(z.size());
  const auto at = [&](int k) { return z[static_cast<std::size_t>(std::clamp(k, 0, n - 1))]; };
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += std::pow(at(k + 1) - 2.0 * at(k) + at(k - 1), 2);
  return sum;
}

/// ∂/∂z_k of the cost by central differences (exact for a quadratic to rounding).
double slope(std::vector<double> z, int k) {
  const double h = 1e-4, z0 = z[static_cast<std::size_t>(k)];
  z[static_cast<std::size_t>(k)] = z0 + h;
  const double up = acceleration(z);
  z[static_cast<std::size_t>(k)] = z0 - h;
  return (up - acceleration(z)) / (2.0 * h);
}

/// The first-order conditions: bounds held, zero slope where no bound is,
/// the slope pressing into a held floor (≥ 0) or ceiling (≤ 0).
void expectOptimal(const std::vector<std::optional<double>>& given, const std::vector<double>& floor,
                   const std::vector<double>& ceiling, const std::vector<double>& z) {
  ASSERT_EQ(z.size(), given.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (given[k]) {
      EXPECT_DOUBLE_EQ(z[k], *given[k]) << k;
      continue;
    }
    EXPECT_GE(z[k], floor[k] - 1e-12) << k;
    EXPECT_LE(z[k], ceiling[k] + 1e-12) << k;
    const double s = slope(z, static_cast<int>(k));
    if (z[k] <= floor[k] + 1e-12)
      EXPECT_GE(s, -1e-9) << "knot " << k << " on its floor";
    else if (z[k] >= ceiling[k] - 1e-12)
      EXPECT_LE(s, 1e-9) << "knot " << k << " on its ceiling";
    else
      EXPECT_NEAR(s, 0.0, 1e-9) << "knot " << k << " free";
  }
}

std::vector<std::optional<double>> ends(int n, double lift, double touch) {
  std::vector<std::optional<double>> given(static_cast<std::size_t>(n + 1));
  given.front() = lift, given.back() = touch;
  return given;
}

TEST(LeastAccelerationProfile, WithoutBoundsItIsTheSmoothRiseAtRestAtBothEnds) {
  const int n = 12;
  const auto given = ends(n, 0.0, 1.0);
  const std::vector<double> floor(n + 1, -kInf), ceiling(n + 1, kInf);
  const std::vector<double> z = leastAccelerationProfile(given, floor, ceiling);
  expectOptimal(given, floor, ceiling, z);
  for (int k = 0; k <= n; ++k) EXPECT_NEAR(z[k] + z[n - k], 1.0, 1e-12) << k;  // point-symmetric about the middle
  for (int k = 1; k <= n; ++k) EXPECT_GT(z[k], z[k - 1]);
}

TEST(LeastAccelerationProfile, AFlatSwingLiftsOverItsWindowAndStaysUnderItsCeiling) {
  // A 20-interval swing on the ground: 3 cm over knots 2..18, at most 6 cm.
  const int n = 20;
  const auto given = ends(n, 0.0, 0.0);
  std::vector<double> floor(n + 1, 0.0), ceiling(n + 1, kInf);
  for (int k = 2; k <= 18; ++k) floor[k] = 0.03;
  const std::vector<double> free_top = leastAccelerationProfile(given, floor, ceiling);
  expectOptimal(given, floor, ceiling, free_top);
  EXPECT_NEAR(free_top[2], 0.03, 1e-12);  // the window's first knot holds the foot up
  EXPECT_GT(free_top[10], 0.06);          // and the foot rises past 6 cm between
  for (int k = 0; k <= n; ++k) ceiling[k] = 0.06;
  const std::vector<double> capped = leastAccelerationProfile(given, floor, ceiling);
  expectOptimal(given, floor, ceiling, capped);
  EXPECT_NEAR(capped[10], 0.06, 1e-12);
  EXPECT_GT(acceleration(capped), acceleration(free_top));
}

TEST(LeastAccelerationProfile, AStepAndAFreeEnd) {
  // Up a 7 cm step with a window over the edge, and the same run with its last end free.
  const int n = 10;
  std::vector<double> floor(n + 1, 0.0), ceiling(n + 1, kInf);
  for (int k = 1; k < n; ++k) floor[k] = (k < 5 ? 0.0 : 0.07) + 0.03;
  for (const bool free_end : {false, true}) {
    auto given = ends(n, 0.0, 0.07);
    if (free_end) given.back().reset(), floor.back() = 0.07;
    const std::vector<double> z = leastAccelerationProfile(given, floor, ceiling);
    expectOptimal(given, floor, ceiling, z);
  }
}

TEST(LeastAccelerationProfile, RefusesAProfileWithNoKnotGiven) {
  const std::vector<std::optional<double>> none(5);
  const std::vector<double> floor(5, 0.0), ceiling(5, kInf);
  EXPECT_THROW(leastAccelerationProfile(none, floor, ceiling), std::invalid_argument);
  EXPECT_THROW(leastAccelerationProfile(ends(4, 0.0, 0.0), std::vector<double>(4, 0.0), ceiling),
               std::invalid_argument);
}

}  // namespace
}  // namespace kleg
