#pragma once
/// Whether the footholds of a plan with optimized swings leave one CoM height
/// at each knot that holds every foot of the knot in its leg's reach box
/// r ± b, as the model checks them (docs/model.md, "Optimized swings"): a
/// foot on the ground at the knot (standing, or lifting off there) at height
/// z asks z − r^z − b^z ≤ c^z ≤ z − r^z + b^z; a swing foot in the clearance
/// window asks P^z ≥ g + clearance and P^z ≤ c^z + r^z + b^z, with g the
/// ground it clears: the highest within the disc of its swing terrain h̄
/// around the foothold it lands on at the knot before touch-down, around the
/// one it left at the knot after lift-off, the lower of the two in between.
/// The box is taken upright, as the centroidal models turn it (a pitching
/// rigid body has more room).

#include <Eigen/Core>
#include <vector>

#include "kleg/core/model/contact_schedule.h"

namespace kleg {

struct Scenario;

class FootHeights {
 public:
  FootHeights(const Scenario& scenario, const ContactSchedule& schedule);

  int knotCount() const { return static_cast<int>(asks_.size()); }
  /// How far the heights the feet of `knot` ask of the CoM miss each other
  /// with the runs' footholds at `feet` (one per run of the schedule), 0 when
  /// some height meets them all [m]; `high` and `low` get the runs of the
  /// highest lower bound and of the lowest upper bound.
  double miss(int knot, const std::vector<Eigen::Vector3d>& feet, int* high, int* low) const;
  /// The sum of miss over every knot [m].
  double totalMiss(const std::vector<Eigen::Vector3d>& feet) const;

 private:
  struct Ask {
    enum class Kind { none, ground, swing } kind = Kind::none;
    enum class Near { lift, touch, lower } near = Near::lift;  ///< a swing's ground g
    int run = -1;         ///< ground: the foot's run; swing: the run it lifts off from
    int touch = -1;       ///< swing: the run it lands for
    int intervals = 0;    ///< swing: n of its air run
    double offset = 0.0;  ///< swing: −r^z plus the clearance (a ground ask takes the box from the leg) [m]
    double half = 0.0;    ///< swing: b^z [m]
    double foot_radius = 0.0;  ///< swing: the foot's radius in h̄'s disc [m]
  };
  /// The highest ground within `radius` of p.
  double groundNear(const Eigen::Vector2d& p, double radius) const;

  const Scenario& scenario_;
  std::vector<std::vector<Ask>> asks_;  ///< [knot][leg]
};

}  // namespace kleg
