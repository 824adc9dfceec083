/// The plan in joint space (docs/outputs.md): whole-body IK, the discrete
/// model's velocities, inverse dynamics under the planned forces, the limit
/// checks.
#include <gtest/gtest.h>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <stdexcept>

#include "kleg/tools/robot/joint_space_ik.h"
#include "test_joint_space_fixtures.h"

namespace kleg {
namespace {

constexpr double kG0 = 9.81;


class Go2Standing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new PinocchioRobot(test::go2()); }
  static void TearDownTestSuite() { delete robot_; }
  static PinocchioRobot* robot_;
};
PinocchioRobot* Go2Standing::robot_ = nullptr;

TEST_F(Go2Standing, IkPutsFeetOnFootholdsAndCoMOnThePlan) {
  const PinocchioRobot& robot = *robot_;
  Plan plan = test::standingPlan(robot, 6, 0.05, kG0);
  // The body 3 cm lower and 1 cm forward, the feet where they stood: the IK
  // must bend the legs, not just copy the stand.
  for (auto& c : plan.com) c += Eigen::Vector3d(0.01, 0.0, -0.03);
  const JointSpacePlan joints = planInJointSpace(robot, plan, test::levelOptions(plan, kG0));
  ASSERT_EQ(joints.q.size(), 7u);
  ASSERT_EQ(joints.names.size(), 12u);
  pinocchio::Data data(robot.model);
  for (std::size_t i = 0; i < joints.q.size(); ++i) {
    const Eigen::VectorXd q = test::configuration(joints, i);
    EXPECT_LT(joints.ik_residual[i], 1e-6);
    const Eigen::Vector3d com = pinocchio::centerOfMass(robot.model, data, q, false);
    pinocchio::updateFramePlacements(robot.model, data);
    EXPECT_LT((com - plan.com[i]).norm(), 1e-6) << "knot " << i;
    for (std::size_t leg = 0; leg < 4; ++leg)
      EXPECT_LT((data.oMf[robot.legs[leg].foot].translation() - plan.foot[0][leg]).norm(), 1e-6) << "leg " << leg;
    // Level, heading x: the base's rotation is the identity.
    EXPECT_LT((data.oMf[robot.base].rotation() - Eigen::Matrix3d::Identity()).norm(), 1e-6);
    // Near the stand, bent a little.
    const Eigen::VectorXd bend = joints.q[i] - robot.q_stand.tail(12);
    EXPECT_LT(bend.lpNorm<Eigen::Infinity>(), 0.3);
    EXPECT_GT(bend.lpNorm<Eigen::Infinity>(), 1e-3);
    for (std::size_t j = 0; j < 12; ++j) {
      EXPECT_GE(joints.q[i][j], joints.lower[j]);
      EXPECT_LE(joints.q[i][j], joints.upper[j]);
    }
  }
}

TEST_F(Go2Standing, StillPlanHasZeroVelocityAndForcesCarryTheWeight) {
  const PinocchioRobot& robot = *robot_;
  const Plan plan = test::standingPlan(robot, 4, 0.05, kG0);
  const JointSpacePlan joints = planInJointSpace(robot, plan, test::levelOptions(plan, kG0));
  const test::Stand stand = test::standOf(robot);
  EXPECT_GT(stand.mass, 10.0);  // Go2: about 15 kg
  pinocchio::Data data(robot.model);
  for (std::size_t i = 0; i < joints.q.size(); ++i) {
    EXPECT_LT(joints.dq[i].lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT(joints.ddq[i].lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_LT(joints.momentum_mismatch[i], 1e-9);
    EXPECT_LT((joints.q[i] - robot.q_stand.tail(12)).lpNorm<Eigen::Infinity>(), 1e-6);
  }
  for (std::size_t i = 0; i < joints.tau.size(); ++i) {
    // The four forces carry the whole weight, legs included.
    EXPECT_LT(joints.base_wrench_residual[i].head<3>().norm(), 1e-9 * stand.mass * kG0);
    // Gravity compensation: τ = g(q) − Σ J_λᵀ F_λ, from Pinocchio directly.
    const Eigen::VectorXd q = test::configuration(joints, i);
    Eigen::VectorXd expected = pinocchio::computeGeneralizedGravity(robot.model, data, q);
    pinocchio::computeJointJacobians(robot.model, data, q);
    pinocchio::updateFramePlacements(robot.model, data);
    for (std::size_t leg = 0; leg < 4; ++leg) {
      Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, robot.model.nv);
      pinocchio::getFrameJacobian(robot.model, data, robot.legs[leg].foot, pinocchio::LOCAL_WORLD_ALIGNED, J);
      expected -= J.topRows<3>().transpose() * plan.force[i][leg];
      // The knee pushes its foot down, away from the body: the body is held up.
      const int knee = robot.legs[leg].v_index.back();
      EXPECT_EQ(robot.joint_names[static_cast<std::size_t>(knee - 6)], robot.legs[leg].name + "_calf_joint");
      const double tau_knee = joints.tau[i][knee - 6];
      EXPECT_GT(std::abs(tau_knee), 2.0) << robot.legs[leg].name;  // [N m]
      EXPECT_LT(tau_knee * J(2, knee), 0.0) << robot.legs[leg].name;
    }
    EXPECT_LT((joints.tau[i] - expected.tail(12)).norm(), 1e-9 * expected.norm());
  }
  const JointSpaceChecks checks = checkJointSpace(joints);
  EXPECT_FALSE(checks.torque.exceeded);
  EXPECT_FALSE(checks.velocity.exceeded);
  EXPECT_FALSE(checks.position.exceeded);
  EXPECT_TRUE(jointSpaceWarnings(joints, checks).empty());
}

TEST_F(Go2Standing, LoweredEffortIsReportedWithJointLegAndTime) {
  PinocchioRobot robot = *robot_;
  const int knee = robot.legs[1].v_index.back();  // FR_calf_joint
  robot.model.upperEffortLimit[knee] = 0.5;
  Plan plan = test::standingPlan(robot, 4, 0.05, kG0);
  plan.force[2][1].z() *= 1.5;  // the worst torque at t = 0.1 s
  const JointSpacePlan joints = planInJointSpace(robot, plan, test::levelOptions(plan, kG0));
  const JointSpaceChecks checks = checkJointSpace(joints);
  ASSERT_TRUE(checks.torque.exceeded);
  EXPECT_EQ(joints.names[static_cast<std::size_t>(checks.torque.joint)], "FR_calf_joint");
  EXPECT_EQ(checks.torque.knot, 2);
  EXPECT_DOUBLE_EQ(checks.torque.limit, 0.5);
  const std::vector<std::string> warnings = jointSpaceWarnings(joints, checks);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("FR_calf_joint (leg FR) torque "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("N m > effort 0.5 N m at t = 0.100 s"), std::string::npos) << warnings[0];
  EXPECT_NE(jointSpaceSummary(joints, checks).find(warnings[0]), std::string::npos);
}

TEST_F(Go2Standing, UnreachableFootholdIsReportedPerKnotAndLeg) {
  const PinocchioRobot& robot = *robot_;
  Plan plan = test::standingPlan(robot, 3, 0.05, kG0);
  plan.foot[1][2].x() -= 0.6;  // RL, interval 1 (knot 1): far behind its hip
  const JointSpacePlan joints = planInJointSpace(robot, plan, test::levelOptions(plan, kG0));
  EXPECT_GT(joints.ik_leg_residual[1][2], 0.1);
  EXPECT_DOUBLE_EQ(joints.ik_residual[1], joints.ik_leg_residual[1][2]);
  EXPECT_LT(joints.ik_residual[0], 1e-6);
  EXPECT_LT(joints.ik_residual[3], 1e-6);  // recovers at the next knots
  for (std::size_t j = 0; j < 12; ++j) {
    EXPECT_GE(joints.q[1][j], joints.lower[j]);
    EXPECT_LE(joints.q[1][j], joints.upper[j]);
  }
  const JointSpaceChecks checks = checkJointSpace(joints);
  EXPECT_EQ(checks.ik_knot, 1);
  EXPECT_EQ(checks.ik_leg, 2);
  const std::vector<std::string> warnings = jointSpaceWarnings(joints, checks);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.back().find("(leg RL) at t = 0.050 s"), std::string::npos) << warnings.back();
}

TEST_F(Go2Standing, LastKnotPutsTheFeetAtTheKnotsOwnPositions) {
  const PinocchioRobot& robot = *robot_;
  const int N = 4;
  Plan plan = test::standingPlan(robot, N, 0.05, kG0);
  // FL lifts for the last interval: 2 cm up at knot N − 1, and at knot N
  // (its own P_N, a free last end) 5 cm up and 3 cm forward.
  plan.contact[N - 1][0] = false;
  plan.force[N - 1][0].setZero();
  plan.foot[N - 1][0] += Eigen::Vector3d(0.0, 0.0, 0.02);
  plan.final_foot[0] += Eigen::Vector3d(0.03, 0.0, 0.05);
  const JointSpacePlan joints = planInJointSpace(robot, plan, test::levelOptions(plan, kG0));
  pinocchio::Data data(robot.model);
  for (const std::size_t i : {std::size_t(N - 1), std::size_t(N)}) {
    pinocchio::framesForwardKinematics(robot.model, data, test::configuration(joints, i));
    EXPECT_LT(joints.ik_residual[i], 1e-6) << "knot " << i;
    for (std::size_t leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d contact = data.oMf[robot.legs[leg].foot].translation() -
                                      robot.legs[leg].foot_radius * Eigen::Vector3d::UnitZ();
      EXPECT_LT((contact - footAtKnot(plan, i, leg)).norm(), 1e-6) << "knot " << i << ", leg " << leg;
    }
  }
}

TEST_F(Go2Standing, VelocitiesAreTheDiscreteModelsDifferences) {
  const PinocchioRobot& robot = *robot_;
  Plan plan = test::standingPlan(robot, 5, 0.04, kG0);
  for (std::size_t i = 0; i < plan.com.size(); ++i) plan.com[i].z() -= 0.004 * static_cast<double>(i * i);
  for (const bool rest : {true, false}) {
    JointSpaceOptions options = test::levelOptions(plan, kG0);
    options.final_rest = rest;
    const JointSpacePlan joints = planInJointSpace(robot, plan, options);
    const std::size_t N = 5;
    for (std::size_t i = 0; i < N; ++i) {
      EXPECT_LT((joints.dq[i] - (joints.q[i + 1] - joints.q[i]) / 0.04).norm(), 1e-9);
      EXPECT_LT((joints.ddq[i] - (joints.dq[i + 1] - joints.dq[i]) / 0.04).norm(), 1e-9);
    }
    EXPECT_GT(joints.dq[N - 1].norm(), 0.01);
    EXPECT_LT((joints.dq[N] - (rest ? Eigen::VectorXd::Zero(12) : joints.dq[N - 1])).norm(), 1e-12);
    EXPECT_EQ(joints.ddq[N].norm(), 0.0);
  }
}

TEST_F(Go2Standing, PlanThatDoesNotFitIsRefused) {
  const PinocchioRobot& robot = *robot_;
  const Plan plan = test::standingPlan(robot, 3, 0.05, kG0);
  JointSpaceOptions options = test::levelOptions(plan, kG0);
  options.heading.pop_back();
  EXPECT_THROW(planInJointSpace(robot, plan, options), std::invalid_argument);
  Plan three_legs = plan;
  for (auto& row : three_legs.contact) row.pop_back();
  EXPECT_THROW(planInJointSpace(robot, three_legs, test::levelOptions(plan, kG0)), std::invalid_argument);
  options = test::levelOptions(plan, kG0);
  options.ik_tolerance = 0.0;
  EXPECT_THROW(planInJointSpace(robot, plan, options), std::invalid_argument);
}

TEST_F(Go2Standing, IkJacobianMatchesFiniteDifferences) {
  const PinocchioRobot& robot = *robot_;
  WholeBodyIk ik(robot, robot.model, {});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = robot.q_stand;
    q.head<3>() = Eigen::Vector3d(unit(random), unit(random), unit(random));
    q.segment<4>(3) = Eigen::Quaterniond(Eigen::Vector4d(unit(random), unit(random), unit(random), 1.0).normalized()).coeffs();
    for (int j = 7; j < robot.model.nq; ++j) q[j] += 0.3 * unit(random);
    IkTarget target;
    target.com = Eigen::Vector3d(unit(random), unit(random), unit(random));
    target.orientation = Eigen::AngleAxisd(unit(random), Eigen::Vector3d(unit(random), unit(random), 1.0).normalized())
                             .toRotationMatrix();
    for (int leg = 0; leg < 4; ++leg) target.contact.emplace_back(unit(random), unit(random), unit(random));
    const Eigen::MatrixXd J = ik.jacobian(q, target);
    ASSERT_EQ(J.rows(), ik.rows());
    ASSERT_EQ(J.cols(), 18);
    constexpr double kStep = 1e-6;
    for (std::size_t c = 0; c < ik.columns().size(); ++c) {
      Eigen::VectorXd dv = Eigen::VectorXd::Zero(robot.model.nv);
      dv[ik.columns()[c]] = kStep;
      const Eigen::VectorXd numeric = (ik.residual(pinocchio::integrate(robot.model, q, dv), target) -
                                       ik.residual(pinocchio::integrate(robot.model, q, -dv), target)) /
                                      (2 * kStep);
      EXPECT_LT((J.col(static_cast<Eigen::Index>(c)) - numeric).norm(), 1e-6 * (1.0 + numeric.norm()))
          << "trial " << trial << ", column " << c;
    }
  }
}

/// A rigid_body plan that satisfies eqs (5)–(8) exactly: CoM, roll, pitch
/// and yaw move from rest to rest on four fixed footholds; the forces are
/// the least-norm ones that give the planned momentum rates.
Plan rigidBodyPlan(const PinocchioRobot& robot, int N, double h, double g0) {
  const test::Stand stand = test::standOf(robot);
  pinocchio::Data data(robot.model);
  pinocchio::ccrba(robot.model, data, robot.q_stand, Eigen::VectorXd::Zero(robot.model.nv));
  const Eigen::Matrix3d I_b = data.Ig.inertia().matrix();
  const double m = stand.mass, T = N * h;
  const auto rest = [](double tau) { return 0.5 * (1.0 - std::cos(2.0 * M_PI * tau)); };  // 0 → 1 → 0, at rest at ends
  const auto jerk = [](double tau) { return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau); };
  Plan plan = test::standingPlan(robot, N, h, g0);
  plan.orientation.resize(static_cast<std::size_t>(N) + 1);
  for (int i = 0; i <= N; ++i) {
    const double tau = i * h / T;
    plan.com[i] = stand.com + Eigen::Vector3d(0.05 * jerk(tau), 0.02 * rest(tau), -0.03 * rest(tau));
    plan.orientation[i] = Eigen::Vector3d(0.15 * rest(tau), -0.2 * rest(tau), 0.1 * jerk(tau));
  }
  const auto R = [](const Eigen::Vector3d& t) {
    return (Eigen::AngleAxisd(t.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(t.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(t.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  };
  // l from eq (5), k from eq (8); both 0 at N (final rest).
  for (int i = 0; i < N; ++i) {
    const Eigen::Vector3d& t = plan.orientation[i];
    Eigen::Matrix3d Tm;
    Tm << std::cos(t.z()) * std::cos(t.y()), -std::sin(t.z()), 0, std::sin(t.z()) * std::cos(t.y()), std::cos(t.z()), 0,
        -std::sin(t.y()), 0, 1;
    plan.lin_mom[i] = m * (plan.com[i + 1] - plan.com[i]) / h;
    plan.ang_mom[i] = R(t) * I_b * R(t).transpose() * Tm * (plan.orientation[i + 1] - t) / h;
  }
  // Forces from eqs (6)–(7): Σ F = l̇ − m g, Σ (S − c) × F = k̇, least norm.
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix<double, 6, 12> A;
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d r = plan.foot[i][leg] - plan.com[i];
      Eigen::Matrix3d cross;
      cross << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      A.block<3, 3>(0, 3 * leg).setIdentity();
      A.block<3, 3>(3, 3 * leg) = cross;
    }
    Vector6d b;
    b << (plan.lin_mom[i + 1] - plan.lin_mom[i]) / h + Eigen::Vector3d(0, 0, m * g0),
        (plan.ang_mom[i + 1] - plan.ang_mom[i]) / h;
    const Eigen::Matrix<double, 12, 1> F = A.completeOrthogonalDecomposition().solve(b);
    for (int leg = 0; leg < 4; ++leg) plan.force[i][leg] = F.segment<3>(3 * leg);
  }
  return plan;
}

TEST(JointSpaceLightLegs, RoundFeetStandOnTheirLowestPointAndPushThere) {
  constexpr double kRadius = 0.02;
  const PinocchioRobot robot = test::lightLeggedBox(kRadius);
  Plan plan = test::standingPlan(robot, 2, 0.05, kG0);
  for (auto& c : plan.com) c.z() -= 0.02;
  // Pushing forward too, so that the contact point's lever (the radius) matters.
  for (auto& row : plan.force)
    for (auto& F : row) F.x() = 0.3 * F.z();
  const JointSpacePlan joints = planInJointSpace(robot, plan, test::levelOptions(plan, kG0));
  pinocchio::Data data(robot.model);
  const Eigen::VectorXd q = test::configuration(joints, 0);
  Eigen::VectorXd expected = pinocchio::computeGeneralizedGravity(robot.model, data, q);
  pinocchio::computeJointJacobians(robot.model, data, q);
  pinocchio::updateFramePlacements(robot.model, data);
  for (std::size_t leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d frame = data.oMf[robot.legs[leg].foot].translation();
    EXPECT_LT((frame - Eigen::Vector3d(0, 0, kRadius) - plan.foot[0][leg]).norm(), 1e-6);
    // The force acts on the foot's material point at the contact point: a
    // point fixed in the foot, r below the frame's origin at this q.
    const pinocchio::Frame& foot = robot.model.frames[robot.legs[leg].foot];
    const Eigen::Vector3d below = data.oMf[robot.legs[leg].foot].rotation().transpose() * Eigen::Vector3d(0, 0, -kRadius);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, robot.model.nv);
    pinocchio::getFrameJacobian(robot.model, data, foot.parentJoint,
                                foot.placement * pinocchio::SE3(Eigen::Matrix3d::Identity(), below),
                                pinocchio::LOCAL_WORLD_ALIGNED, J);
    expected -= J.topRows<3>().transpose() * plan.force[0][leg];
  }
  EXPECT_LT((joints.tau[0] - expected.tail(12)).norm(), 1e-9 * expected.norm());
}

TEST(JointSpaceLightLegs, BaseWrenchResidualIsWhatTheLegsWeigh) {
  const PinocchioRobot robot = test::lightLeggedBox();
  const test::Stand stand = test::standOf(robot);
  const double m = stand.mass;
  EXPECT_NEAR(m, 10.01, 1e-9);
  double foot_z = 0.0;
  for (const auto& p : stand.contact) foot_z += p.z() / 4;
  const double nominal_height = stand.com.z() - foot_z;
  EXPECT_NEAR(nominal_height, 0.4 * std::cos(0.8), 1e-3);

  const int N = 50;
  const double h = 0.02;
  const Plan plan = rigidBodyPlan(robot, N, h, kG0);
  JointSpaceOptions options;
  options.gravity = Eigen::Vector3d(0, 0, -kG0);
  const JointSpacePlan joints = planInJointSpace(robot, plan, options);
  for (std::size_t i = 0; i < joints.ik_residual.size(); ++i) ASSERT_LT(joints.ik_residual[i], 1e-6) << "knot " << i;

  // The plan moves: its momentum rates are well above the bounds below.
  double largest_moment = 0.0, largest_force_change = 0.0, largest_momentum = 0.0, worst_mismatch = 0.0;
  for (int i = 0; i < N; ++i) {
    largest_moment = std::max(largest_moment, ((plan.ang_mom[i + 1] - plan.ang_mom[i]) / h).norm());
    largest_force_change = std::max(largest_force_change, ((plan.lin_mom[i + 1] - plan.lin_mom[i]) / h).norm());
  }
  for (int i = 0; i <= N; ++i) {
    largest_momentum = std::max(largest_momentum, plan.ang_mom[i].norm());
    worst_mismatch = std::max(worst_mismatch, joints.momentum_mismatch[i]);
  }
  EXPECT_GT(largest_moment, 0.03 * m * kG0 * nominal_height);
  EXPECT_GT(largest_force_change, 0.03 * m * kG0);
  const JointSpaceChecks checks = checkJointSpace(joints);
  EXPECT_LT(checks.base_force, 0.01 * m * kG0);
  EXPECT_LT(checks.base_moment, 0.01 * m * kG0 * nominal_height);
  EXPECT_LT(worst_mismatch, 0.05 * largest_momentum);
}

}  // namespace
}  // namespace kleg
