#include "kleg/core/terrain_pass/foothold_snapping.h"

#include <optional>

#include "kleg/core/problem/nominal_foothold.h"
#include "kleg/core/problem/rotation.h"
#include "kleg/core/input/error.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/pass_text.h"

namespace kleg {

std::vector<SnappedFoothold> snapFootholds(const Scenario& scenario, const ContactSchedule& schedule,
                                           const ReferencePath& path, const GroundCells& cells) {
  const Terrain& terrain = *scenario.environment.terrain;
  const double dt = scenario.gait.dt;
  std::vector<SnappedFoothold> footholds;
  for (const ContactRun& run : schedule.runs()) {
    const Leg& leg = scenario.robot.legs[static_cast<std::size_t>(run.leg)];
    const double t_mid = run.middleTime(dt);
    const double psi = path.yaw(t_mid);
    const Eigen::Vector2d target = nominalFoothold(path, run, dt, leg.nominal).head<2>();
    const std::optional<Eigen::Vector2d> snapped = cells.nearestFoothold(target, target, psi, leg.range.head<2>());
    if (!snapped)
      throw InputError(scenario.where("environment"), "environment",
                       "no foothold within reach of leg " + leg.name + " at t = " + shortNumber(t_mid) +
                           " s near " + groundPoint(target) + ": " +
                           cells.whyRefused(cells.cellsWithin(target, psi, leg.range.head<2>())));
    // The box may reach as far as the leg does, in world axes.
    const Eigen::Vector2d reach = yawRotation(psi).topLeftCorner<2, 2>().cwiseAbs() * leg.range.head<2>();
    footholds.push_back({Eigen::Vector3d(snapped->x(), snapped->y(), terrain.height(snapped->x(), snapped->y())),
                         cells.footholdBox(*snapped, reach), (*snapped - target).norm()});
  }
  return footholds;
}

}  // namespace kleg
