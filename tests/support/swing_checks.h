#pragma once
/// The check of a solved plan's optimized swings that the stairs tests
/// share: every foot of an air run inside its reach box around the CoM (to
/// 1e-6) at every knot of the run, and every P above the terrain, by the
/// clearance inside the run's window.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "kleg/core/model/air_run.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/problem/planning_problem.h"

namespace kleg::test {

/// Checks the swings of the plan x of `pp`; returns how many P it checked.
inline int expectSwingsInBoxesAndClear(const PlanningProblem& pp, const Eigen::VectorXd& x) {
  const Layout& L = pp.layout;
  const Robot& robot = pp.scenario->robot;
  const Terrain& terrain = *pp.scenario->environment.terrain;
  int knots = 0;
  for (const AirRun& run : L.air_runs) {
    const Leg& leg = robot.legs[static_cast<std::size_t>(run.leg)];
    for (int j = run.first; j <= run.last + 1; ++j) {
      const int at = L.airFootIndex(run, j);
      if (at < 0) continue;
      const Eigen::Vector3d p = x.segment<3>(at);
      const Eigen::Vector3d local =
          yawRotation(pp.reference.yaw[static_cast<std::size_t>(j)]).transpose() * (p - x.segment<3>(L.comIndex(j)));
      for (int a = 0; a < 3; ++a)
        EXPECT_LE(std::abs(local[a] - leg.nominal[a]), leg.range[a] + 1e-6)
            << leg.name << " knot " << j << " axis " << a;
      if (L.swingIndex(j, run.leg) < 0) continue;
      ++knots;
      const double above = p.z() - terrain.height(p.x(), p.y());
      EXPECT_GE(above, (run.inClearanceWindow(j) ? robot.swing_clearance : 0.0) - 1e-6)
          << leg.name << " knot " << j;
    }
  }
  return knots;
}

}  // namespace kleg::test
