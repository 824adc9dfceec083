#include "kleg/core/terrain_pass/swing_guess.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain/swing_terrain.h"

namespace kleg {

namespace {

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
  for (int k = 0; k <= n; ++k) {
    const bool given = (k == 0 && request.lift) || (k == n && request.touch);
    if (given) continue;
    Eigen::Vector3d& p = guess.knots[static_cast<std::size_t>(k)];
    const double floor = swing.height(p.x(), p.y()) + (inClearanceWindow(k, n) ? request.clearance : 0.0);
    p.z() = std::max(p.z(), floor);
  }
  return guess;
}

}  // namespace kleg
