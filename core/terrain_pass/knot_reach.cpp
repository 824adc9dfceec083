#include "kleg/core/terrain_pass/knot_reach.h"

#include "kleg/core/model/nominal_foothold.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {

std::vector<HalfPlane> KnotReach::sides() const {
  std::vector<HalfPlane> sides;
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector2d u = R.col(a);
    sides.push_back({u, u.dot(center) - half[a]});    // u·p ≥ u·c − b
    sides.push_back({-u, -u.dot(center) - half[a]});  // u·p ≤ u·c + b
  }
  return sides;
}

Eigen::AlignedBox2d KnotReach::bounds() const {
  const Eigen::Vector2d extent = R.cwiseAbs() * half;
  return Eigen::AlignedBox2d(center - extent, center + extent);
}

RunReach::RunReach(const Scenario& scenario, const ContactSchedule& schedule, const ReferencePath& path)
    : scenario_(scenario), schedule_(schedule), path_(path), dt_(scenario.gait.dt) {}

KnotReach RunReach::at(int leg, int knot) const {
  const Leg& l = scenario_.robot.legs[static_cast<std::size_t>(leg)];
  const double t = knot * dt_, psi = path_.yaw(t);
  const Eigen::Matrix2d R = yawRotation(psi).topLeftCorner<2, 2>();
  return {path_.position(t).head<2>() + R * l.nominal.head<2>(), R, psi, l.range.head<2>()};
}

std::vector<int> RunReach::knotsOf(const ContactRun& run) const {
  const bool lift_off = scenario_.robot.optimizesSwings() && run.last + 1 < schedule_.intervalCount();
  std::vector<int> knots;
  for (int i = run.first; i <= run.last + (lift_off ? 1 : 0); ++i) knots.push_back(i);
  return knots;
}

std::vector<KnotReach> RunReach::boxesOf(const ContactRun& run) const {
  std::vector<KnotReach> boxes;
  for (int knot : knotsOf(run)) boxes.push_back(at(run.leg, knot));
  return boxes;
}

Eigen::Vector2d RunReach::nominal(const ContactRun& run) const {
  return nominalFoothold(path_, run, dt_, legOf(run).nominal).head<2>();
}

const Leg& RunReach::legOf(const ContactRun& run) const {
  return scenario_.robot.legs[static_cast<std::size_t>(run.leg)];
}

}  // namespace kleg
