/// The rigid-body model's blocks beyond their derivatives (test_blocks.cpp
/// checks those): level, the body-frame box is the heading-frame box, and the
/// rotational kinematics (8) turn the body the way its angular momentum
/// points.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <memory>

#include "kleg/core/blocks/body_reachability_constraint.h"
#include "kleg/core/blocks/orientation_dynamics_constraint.h"
#include "kleg/core/blocks/reachability_constraint.h"
#include "kleg/core/model/euler_rate_map.h"
#include "support/derivative_check.h"

namespace kleg::test {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kDt = 0.1;  ///< [s]

/// Two knots and one interval with two legs down; x holds c, θ, k at the
/// knots and one foothold per leg.
struct OneInterval {
  Layout layout;
  KnotReference reference;
  std::vector<Leg> legs{{"front", Vector3d(0.3, 0.2, -0.45), Vector3d(0.15, 0.1, 0.1)},
                        {"hind", Vector3d(-0.3, -0.2, -0.45), Vector3d(0.12, 0.08, 0.05)}};
  VectorXd x = VectorXd::Zero(24);

  explicit OneInterval(double yaw) {
    layout.dt = kDt;
    layout.leg_count = 2;
    layout.interval_count = 1;
    layout.knot_count = 2;
    layout.spans = {PhaseSpan{0, 0, 1, {0, 1}}};
    layout.schedule = std::make_shared<ContactSchedule>(layout.spans, 2, 1);
    layout.com = 0;
    layout.orientation = 6;
    layout.ang_mom = 12;
    layout.foothold = {18, 21};
    reference.yaw = {yaw, yaw};
    x.segment<3>(0) << 0.1, -0.05, 0.5;
    x.segment<3>(6) << 0.0, 0.0, yaw;
    x.segment<3>(18) << 0.45, 0.3, 0.02;
    x.segment<3>(21) << -0.2, -0.25, -0.01;
  }
};

TEST(BodyReachability, LevelItIsTheHeadingFrameBox) {
  for (double yaw : {0.0, 0.7, -2.5}) {
    OneInterval p(yaw);
    const ReachabilityConstraint heading(p.layout, p.reference, p.legs, 0, 1, {0, 1});
    const BodyReachabilityConstraint body(p.layout, p.legs, 0, 1, {0, 1});
    ASSERT_EQ(body.rows(), heading.rows());
    EXPECT_EQ(body.name(), heading.name());
    EXPECT_EQ(body.lower(), heading.lower());
    EXPECT_EQ(body.upper(), heading.upper());
    VectorXd g_heading(heading.rows()), g_body(body.rows());
    heading.values(p.x.data(), g_heading.data());
    body.values(p.x.data(), g_body.data());
    EXPECT_LT((g_body - g_heading).cwiseAbs().maxCoeff(), 1e-15) << "yaw " << yaw;
    // The same dependence on the CoM and the footholds; the body block alone on θ.
    const Eigen::MatrixXd J_heading = blockJacobian(heading, p.x), J_body = blockJacobian(body, p.x);
    EXPECT_LT((J_body.leftCols(6) - J_heading.leftCols(6)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((J_body.rightCols(6) - J_heading.rightCols(6)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_GT(J_body.middleCols(6, 3).cwiseAbs().maxCoeff(), 0.1);
  }
}

TEST(BodyReachability, APitchedBodySeesAFootBelowItMoveForward) {
  OneInterval p(0.0);
  const BodyReachabilityConstraint body(p.layout, p.legs, 0, 1, {0, 1});
  VectorXd level(body.rows()), pitched(body.rows());
  body.values(p.x.data(), level.data());
  p.x[7] = 0.2;  // nose down: the body's x axis tilts towards −z
  body.values(p.x.data(), pitched.data());
  // A foot below the CoM lies ahead along the tilted body axis.
  EXPECT_GT(pitched[0], level[0] + 0.05);
  EXPECT_NEAR(pitched[1], level[1], 1e-15);  // a pitch leaves the lateral offset
}

/// θ_{i+1} that satisfies (8) from θ_i and k_i: the rows are linear in θ_{i+1},
/// with ∂g/∂θ_{i+1} = T(θ_i), so one Newton step from θ_i is exact.
Vector3d nextOrientation(OneInterval& p, const OrientationDynamicsConstraint& dynamics) {
  p.x.segment<3>(9) = p.x.segment<3>(6);
  Vector3d g;
  dynamics.values(p.x.data(), g.data());
  const Vector3d theta = p.x.segment<3>(6);
  return theta - EulerRateMap(theta).matrix().inverse() * g;
}

TEST(OrientationDynamics, PositiveYawMomentumTurnsTheBodyLeft) {
  const Eigen::Matrix3d inertia = Vector3d(0.4, 1.1, 1.3).asDiagonal();
  for (double yaw : {0.0, 1.2}) {
    OneInterval p(yaw);
    const OrientationDynamicsConstraint dynamics(p.layout, inertia, 0, 1);
    EXPECT_EQ(dynamics.name(), "orientation dynamics");
    EXPECT_EQ(dynamics.rows(), 3);
    EXPECT_EQ(dynamics.lower(), Vector3d::Zero());
    EXPECT_EQ(dynamics.upper(), Vector3d::Zero());
    p.x.segment<3>(12) << 0.0, 0.0, 2.6;  // k_z [kg m²/s]
    const Vector3d turned = nextOrientation(p, dynamics) - p.x.segment<3>(6);
    // ψ̇ = k_z / I_zz about the vertical, and no roll or pitch.
    EXPECT_NEAR(turned[2], kDt * 2.6 / 1.3, 1e-14);
    EXPECT_NEAR(turned.head<2>().norm(), 0.0, 1e-14);
    p.x[14] = -2.6;
    EXPECT_LT(nextOrientation(p, dynamics)[2] - yaw, 0.0);
  }
}

TEST(OrientationDynamics, MomentumActsAboutTheBodyAxesItIsAlong) {
  // Facing +y (yaw π/2) the body's pitch axis, its y, is the world −x: angular
  // momentum along world −x pitches the body (nose down), resisted by I_yy.
  const Eigen::Matrix3d inertia = Vector3d(0.4, 1.1, 1.3).asDiagonal();
  OneInterval p(M_PI / 2);
  const OrientationDynamicsConstraint dynamics(p.layout, inertia, 0, 1);
  p.x.segment<3>(12) << -0.55, 0.0, 0.0;
  const Vector3d turned = nextOrientation(p, dynamics) - p.x.segment<3>(6);
  EXPECT_NEAR(turned[1], kDt * 0.55 / 1.1, 1e-14);  // the pitch inertia is the one that resists
  EXPECT_NEAR(turned[0], 0.0, 1e-14);
  EXPECT_NEAR(turned[2], 0.0, 1e-14);
}

TEST(OrientationDynamics, RefusesAnInertiaThatIsNotPositiveDefinite) {
  OneInterval p(0.0);
  EXPECT_THROW(OrientationDynamicsConstraint(p.layout, Vector3d(1.0, -1.0, 1.0).asDiagonal(), 0, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace kleg::test
