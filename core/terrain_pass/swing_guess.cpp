#include "kleg/core/terrain_pass/swing_guess.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain/swing_terrain.h"
#include "kleg/core/terrain_pass/least_acceleration_profile.h"

namespace kleg {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The share s(k/n) − s((k−1)/n) of the way from S_lift to S_touch that step k takes.
double stepOf(int k, int n) {
  return MinimumJerkPath::s(static_cast<double>(k) / n) - MinimumJerkPath::s(static_cast<double>(k - 1) / n);
}

}  // namespace

double largestGuessShare(int n) {
  double largest = 0.0;
  for (int k = 1; k <= n; ++k) largest = std::max(largest, stepOf(k, n));
  return largest;
}

SwingGuess swingGuess(const Terrain& terrain, const SwingGuessRequest& request) {
  const int n = request.intervals;
  if (!request.lift && !request.touch) throw std::invalid_argument("swing guess: neither end of the air run is known");
  if (n < 1) throw std::invalid_argument("swing guess: an air run has at least one interval");
  if (!(request.clearance >= 0.0) || !(request.foot_radius >= 0.0))
    throw std::invalid_argument("swing guess: clearance and foot radius must be ≥ 0");
  const auto box_size = static_cast<std::size_t>(n + 1);
  if ((!request.highest.empty() || !request.lowest.empty()) &&
      (request.highest.size() != box_size || request.lowest.size() != box_size))
    throw std::invalid_argument("swing guess: the reach box's heights need one value per knot");
  const Eigen::Vector3d from = request.lift ? *request.lift : *request.touch;
  const Eigen::Vector3d to = request.touch ? *request.touch : *request.lift;

  SwingGuess guess;
  Eigen::AlignedBox2d region;
  for (int k = 0; k <= n; ++k) {
    guess.knots.push_back(k == n ? to : from + MinimumJerkPath::s(static_cast<double>(k) / n) * (to - from));
    region.extend(guess.knots.back().head<2>());
  }
  const double largest_step = (to - from).head<2>().norm() * largestGuessShare(n);
  guess.radius = swingDiscRadius(request.foot_radius, largest_step);
  const SwingTerrain swing(terrain, guess.radius, region);
  const double margin = kSwingGuessMargin;
  std::vector<std::optional<double>> given(static_cast<std::size_t>(n + 1));
  std::vector<double> floor(static_cast<std::size_t>(n + 1)), ceiling(static_cast<std::size_t>(n + 1), kInf);
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector3d& p = guess.knots[static_cast<std::size_t>(k)];
    if ((k == 0 && request.lift) || (k == n && request.touch)) {
      given[k] = p.z();
      continue;
    }
    floor[k] = swing.height(p.x(), p.y()) + (inClearanceWindow(k, n) ? request.clearance : 0.0) + margin;
    if (!request.highest.empty()) {
      floor[k] = std::max(floor[k], request.lowest[k] + margin);
      ceiling[k] = request.highest[k] - margin;
    }
  }
  const std::vector<double> z = leastAccelerationProfile(given, floor, ceiling);
  for (int k = 0; k <= n; ++k) guess.knots[static_cast<std::size_t>(k)].z() = z[k];
  return guess;
}

}  // namespace kleg
