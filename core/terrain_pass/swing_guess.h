#pragma once
/// The starting guess of one air run's swing foot (docs/model.md): the
/// knots a … b + 1 of the run, straight across in x and y, raised over the
/// swing terrain h̄ so that every knot of the clearance window clears it by
/// the clearance and every other free knot lies on or above it — over steps,
/// stair edges and gap edges alike.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kleg/core/model/air_run.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

struct SwingGuessRequest {
  std::optional<Eigen::Vector3d> lift;   ///< S_lift, the foot at knot a; none for a free first end
  std::optional<Eigen::Vector3d> touch;  ///< S_touch, the foot at knot b + 1; none for a free last end
  int intervals = 0;                     ///< n = b + 1 − a ≥ 1
  double clearance = 0.0;                ///< robot.swing_clearance [m]
  double foot_radius = 0.0;              ///< the foot's radius in h̄'s disc [m]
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
/// stay over the one foothold a free end leaves); z is the same blend of the
/// ends' heights, raised to h̄ + clearance in the window and to h̄ at the
/// other free knots. h̄'s disc has radius foot_radius + half the largest
/// step between the guessed knots. std::invalid_argument without either
/// end, with n < 1 or with a negative clearance or foot radius.
SwingGuess swingGuess(const Terrain& terrain, const SwingGuessRequest& request);

}  // namespace kleg
