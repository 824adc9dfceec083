/// The drawn swing arcs (robot.swing: drawn): relative to the CoM in the
/// frame of the reach box, they stay inside the box wherever it leaves room
/// above the swing terrain, and summary.txt names the worst excursion that
/// remains (none on gap_wide; on the stairs where a landing is higher than
/// the box reaches).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "kleg/core/model/euler_rotation.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/output/solution_writer.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

/// How far the foot of `leg` at knot i lies outside its reach box, per axis
/// (negative inside), in the frame the model's reach rows use.
Eigen::Vector3d outsideBox(const Solved& s, int leg, std::size_t i) {
  const Leg& l = s.problem.scenario->robot.legs[static_cast<std::size_t>(leg)];
  const Eigen::Matrix3d R = s.plan.orientation.empty() ? yawRotation(s.problem.reference.yaw[i])
                                                       : EulerRotation(s.plan.orientation[i]).matrix();
  const Eigen::Vector3d q = R.transpose() * (s.plan.foot[i][static_cast<std::size_t>(leg)] - s.plan.com[i]);
  return (q - l.nominal).cwiseAbs() - l.range;
}

/// Checks every arc of `s` (knots strictly between a lift-off and its
/// touch-down): inside its box in x and y, never below the ground, at its
/// foothold at lift-off; returns the largest excursion in z.
double checkArcs(const Solved& s) {
  const Terrain& terrain = *s.problem.scenario->environment.terrain;
  const auto& contact = s.plan.contact;
  double worst_z = 0.0;
  int arcs = 0;
  for (int leg = 0; leg < s.problem.layout.leg_count; ++leg) {
    const std::size_t l = static_cast<std::size_t>(leg);
    for (std::size_t a = 1; a < contact.size(); ++a) {
      if (contact[a][l] || !contact[a - 1][l]) continue;
      std::size_t end = a;  // the touch-down knot
      while (end < contact.size() && !contact[end][l]) ++end;
      if (end == contact.size()) break;
      ++arcs;
      EXPECT_EQ(s.plan.foot[a][l], s.plan.foot[a - 1][l]) << "leg " << leg << " lifts off at knot " << a;
      for (std::size_t i = a + 1; i < end; ++i) {
        const Eigen::Vector3d outside = outsideBox(s, leg, i);
        EXPECT_LE(outside.head<2>().maxCoeff(), 1e-9) << "leg " << leg << " knot " << i;
        const Eigen::Vector3d& p = s.plan.foot[i][l];
        EXPECT_GE(p.z(), terrain.height(p.x(), p.y()) - 1e-12) << "leg " << leg << " knot " << i;
        worst_z = std::max(worst_z, outside.z());
      }
    }
  }
  EXPECT_GT(arcs, 8);
  return worst_z;
}

std::string summaryOf(const Solved& s) { return summaryText(s.problem, s.plan, s.result, 0.0, 0.0); }

TEST(DrawnSwings, StayInTheirBoxesOverTheWideGap) {
  // Drawn in the world between lift-off and touch-down, the arcs of
  // gap_wide left their boxes by up to 0.194 m (LF, t = 1.15 s): the body
  // flies on over the gap while the foot trails.
  const Solved s = solve(exampleText("gap_wide.yaml"));
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  EXPECT_LE(checkArcs(s), 1e-9);
  const SwingExcursion worst = worstSwingExcursion(s.problem, s.plan);
  EXPECT_EQ(worst.leg, -1);
  EXPECT_EQ(worst.distance, 0.0);
  EXPECT_EQ(summaryOf(s).find("drawn swing arcs"), std::string::npos);
}

TEST(DrawnSwings, LeaveTheirBoxesOnTheStairsOnlyWhereTheLandingIsAboveIt) {
  // Drawn in the world, the stairs' arcs left their boxes by up to 0.090 m
  // (RF, t = 1.52 s). Relative to the CoM they stay in x and y; RF's last
  // swing reaches over the edge to the landing (h̄ = 0.21 m) with the box's
  // top 0.35 m below a CoM at 0.55 m: 0.01 m too low for the ground.
  const Solved s = solve(exampleText("stairs.yaml"));
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const double worst_z = checkArcs(s);
  const SwingExcursion worst = worstSwingExcursion(s.problem, s.plan);
  EXPECT_NEAR(worst.distance, worst_z, 1e-12);
  EXPECT_GT(worst.distance, 0.0);
  EXPECT_LT(worst.distance, 0.02);
  ASSERT_EQ(worst.leg, 1);
  const std::size_t i = static_cast<std::size_t>(std::lround(worst.time / s.problem.layout.dt));
  const Eigen::Vector3d& p = s.plan.foot[i][1];
  EXPECT_NEAR(p.z(), 0.21, 1e-6);  // on h̄, the landing, not higher
  EXPECT_NEAR(p.z() - s.plan.com[i].z() - (-0.45 + 0.10), worst.distance, 1e-9);
  char line[128];
  std::snprintf(line, sizeof line, "drawn swing arcs: leave their reach boxes by up to %.3f m (RF, t = %.3f s)\n",
                worst.distance, worst.time);
  EXPECT_NE(summaryOf(s).find(line), std::string::npos) << summaryOf(s);
}

TEST(DrawnSwings, TurnWithTheBody) {
  // A rigid-body turn: the boxes turn with θ_i, and the arcs with them.
  const Solved s = solve(exampleText("quadruped_turn.yaml"));
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  ASSERT_FALSE(s.plan.orientation.empty());
  EXPECT_LE(checkArcs(s), 1e-9);
  EXPECT_EQ(worstSwingExcursion(s.problem, s.plan).leg, -1);
}

}  // namespace
}  // namespace kleg::test
