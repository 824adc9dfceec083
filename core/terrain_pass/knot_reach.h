#pragma once
/// A leg's reach box at the knots of a contact run, in the ground plane, as
/// the NLP holds the run's foothold in it: at knot i the foot stands within
/// c_ref(t_i) + R(ψ_i) r_λ ± R(ψ_i) b_λ, at every knot first … last of the
/// run, and with optimized swings at the lift-off knot last + 1 too when an
/// air run follows (the model holds S_lift there). The stone choice and the
/// foothold snapping both ask it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain/convex_polygon.h"

namespace kleg {

struct Leg;
struct Scenario;

/// One knot's box: the foot within center ± R·half.
struct KnotReach {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< the leg's nominal place [m]
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();   ///< the reference heading's rotation
  double yaw = 0.0;                                  ///< [rad]
  Eigen::Vector2d half = Eigen::Vector2d::Zero();    ///< the leg's half-ranges b^x, b^y [m]

  bool holds(const Eigen::Vector2d& p) const {
    return ((R.transpose() * (p - center)).cwiseAbs().array() <= half.array() + 1e-9).all();
  }
  /// The box as four half-planes, inside ≥ 0.
  std::vector<HalfPlane> sides() const;
  /// The world-axis box around it [m].
  Eigen::AlignedBox2d bounds() const;
};

/// The boxes of the runs of one schedule along one reference.
class RunReach {
 public:
  RunReach(const Scenario& scenario, const ContactSchedule& schedule, const ReferencePath& path);

  KnotReach at(int leg, int knot) const;
  /// The knots whose box holds the run's foothold, in time order.
  std::vector<int> knotsOf(const ContactRun& run) const;
  std::vector<KnotReach> boxesOf(const ContactRun& run) const;
  /// The run's nominal foothold (nominal_foothold.h) in the ground plane [m].
  Eigen::Vector2d nominal(const ContactRun& run) const;
  const Leg& legOf(const ContactRun& run) const;

  const Scenario& scenario() const { return scenario_; }
  const ContactSchedule& schedule() const { return schedule_; }
  const ReferencePath& path() const { return path_; }
  double dt() const { return dt_; }

 private:
  const Scenario& scenario_;
  const ContactSchedule& schedule_;
  const ReferencePath& path_;
  double dt_;
};

}  // namespace kleg
