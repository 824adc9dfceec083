#pragma once
/// The starting guess of one air run's swing foot (docs/model.md): the
/// knots a … b + 1 of the run, straight across in x and y, at the heights of
/// least acceleration that keep every knot of the clearance window above the
/// swing terrain h̄ by the clearance, every other free knot above h̄ and
/// every knot inside the reach box's heights — over steps, stair edges and
/// gap edges alike.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kleg/core/model/air_run.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// How far inside the clearance and the reach box the guess keeps the knots
/// those bounds hold [m]: on the trot kleg-ipm then takes 3, 3, 4 and 5
/// iterations at Δt = 0.02 … 0.0025 (kleg_bench_swing), against 4, 3, 4, 5
/// on the bounds themselves and 4, 4, 4, 5 at 1 mm.
constexpr double kSwingGuessMargin = 0.002;

struct SwingGuessRequest {
  std::optional<Eigen::Vector3d> lift;   ///< S_lift, the foot at knot a; none for a free first end
  std::optional<Eigen::Vector3d> touch;  ///< S_touch, the foot at knot b + 1; none for a free last end
  int intervals = 0;                     ///< n = b + 1 − a ≥ 1
  double clearance = 0.0;                ///< robot.swing_clearance [m]
  double foot_radius = 0.0;              ///< the foot's radius in h̄'s disc [m]
  /// Per knot a + k, the lowest and highest P^z the reach box allows around
  /// the guessed CoM [m]; empty: no box.
  std::vector<double> lowest, highest;
};

struct SwingGuess {
  /// P at knots a + k, k = 0 … n: the given footholds at the ends they
  /// have, the guess at every other knot (a free end included).
  std::vector<Eigen::Vector3d> knots;
  double radius = 0.0;  ///< the disc radius of the h̄ the knots clear [m]
};

/// The largest share s(k/n) − s((k−1)/n) of the way from S_lift to S_touch
/// that one step of the guess takes (the middle one), n ≥ 1.
double largestGuessShare(int n);

/// The guess of one air run, from one construction of its h̄. In x and y the
/// knots follow the minimum-jerk blend s(k/n) from S_lift to S_touch (they
/// stay over the one foothold a free end leaves); z is the profile of least
/// acceleration (least_acceleration_profile.h, at rest at both ends, as the
/// swing smoothness cost has it) between the ends' heights over h̄ +
/// clearance in the window and h̄ at the other free knots, and under the
/// box's highest, each bound held kSwingGuessMargin inside. h̄'s disc has
/// radius foot_radius + half the largest step between the guessed knots. std::invalid_argument without either
/// end, with n < 1 or with a negative clearance or foot radius.
SwingGuess swingGuess(const Terrain& terrain, const SwingGuessRequest& request);

}  // namespace kleg
