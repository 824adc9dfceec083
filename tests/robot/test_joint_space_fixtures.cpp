#include "test_joint_space_fixtures.h"

#include <gtest/gtest.h>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/frames.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace kleg::test {

PinocchioRobot go2() {
  const std::string dir = std::string(KLEG_ROBOTS_DIR) + "/go2_description";
  UrdfRobot robot;
  robot.urdf = dir + "/urdf/go2.urdf";
  robot.srdf = dir + "/srdf/go2.srdf";
  robot.srdf_config = "standing";
  for (const char* leg : {"FL", "FR", "RL", "RR"}) robot.legs.push_back({leg, std::string(leg) + "_foot", {}, {}, {}});
  return loadPinocchioRobot(robot);
}

namespace {

std::string link(const std::string& name, double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& inertia) {
  std::ostringstream out;
  out.precision(17);
  out << "  <link name=\"" << name << "\"><inertial><origin xyz=\"" << com.transpose() << "\"/><mass value=\"" << mass
      << "\"/><inertia ixx=\"" << inertia.x() << "\" iyy=\"" << inertia.y() << "\" izz=\"" << inertia.z()
      << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  return out.str();
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child, const Eigen::Vector3d& at,
                  const char* axis, double lower, double upper) {
  std::ostringstream out;
  out << "  <joint name=\"" << name << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\"" << child
      << "\"/><origin xyz=\"" << at.transpose() << "\"/><axis xyz=\"" << axis << "\"/><limit lower=\"" << lower
      << "\" upper=\"" << upper << "\" effort=\"50\" velocity=\"30\"/></joint>\n";
  return out.str();
}

}  // namespace

PinocchioRobot lightLeggedBox(std::optional<double> foot_radius) {
  constexpr double kBody = 10.0, kLength = 0.6, kWidth = 0.3, kHeight = 0.1, kLink = 0.2;
  constexpr double kLinkMass = kBody * 1e-3 / 12;  // 12 links: 0.1 % of the body
  const Eigen::Vector3d tiny = Eigen::Vector3d::Constant(1e-8);
  std::ostringstream urdf;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"light_box\">\n"
       << link("body", kBody, Eigen::Vector3d::Zero(),
               kBody / 12 *
                   Eigen::Vector3d(kWidth * kWidth + kHeight * kHeight, kLength * kLength + kHeight * kHeight,
                                   kLength * kLength + kWidth * kWidth));
  UrdfRobot robot;
  for (const char* leg : {"LF", "RF", "LH", "RH"}) {
    const std::string l = leg;
    const Eigen::Vector3d hip((l[1] == 'F' ? 0.5 : -0.5) * kLength, (l[0] == 'L' ? 0.5 : -0.5) * kWidth, 0.0);
    const Eigen::Vector3d mid(0.0, 0.0, -0.5 * kLink), down(0.0, 0.0, -kLink);
    urdf << link(l + "_hip", kLinkMass, Eigen::Vector3d::Zero(), tiny) << link(l + "_thigh", kLinkMass, mid, tiny)
         << link(l + "_shank", kLinkMass, mid, tiny) << "  <link name=\"" << l << "_foot\"/>\n"
         << joint(l + "_hip_roll", "body", l + "_hip", hip, "1 0 0", -0.8, 0.8)
         << joint(l + "_thigh_pitch", l + "_hip", l + "_thigh", Eigen::Vector3d::Zero(), "0 1 0", -2.0, 2.0)
         << joint(l + "_knee", l + "_thigh", l + "_shank", down, "0 1 0", -2.6, -0.1)
         << "  <joint name=\"" << l << "_foot_fixed\" type=\"fixed\"><parent link=\"" << l << "_shank\"/><child link=\""
         << l << "_foot\"/><origin xyz=\"" << down.transpose() << "\"/></joint>\n";
    robot.legs.push_back({l, l + "_foot", {}, {}, foot_radius});
    robot.stand[l + "_hip_roll"] = 0.0;
    robot.stand[l + "_thigh_pitch"] = 0.8;
    robot.stand[l + "_knee"] = -1.6;
  }
  urdf << "</robot>\n";
  // One file a process: the tests run side by side, each in its own.
  const std::string name = "kleg_light_box_" + std::to_string(::getpid()) + ".urdf";
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path) << urdf.str();
  robot.urdf = path;
  return loadPinocchioRobot(robot);
}

Stand standOf(const PinocchioRobot& robot) {
  pinocchio::Data data(robot.model);
  Stand stand;
  stand.com = pinocchio::centerOfMass(robot.model, data, robot.q_stand, false);
  pinocchio::updateFramePlacements(robot.model, data);
  for (const LegChain& leg : robot.legs)
    stand.contact.push_back(data.oMf[leg.foot].translation() - leg.foot_radius * Eigen::Vector3d::UnitZ());
  stand.mass = data.mass[0];
  return stand;
}

Plan standingPlan(const PinocchioRobot& robot, int N, double h, double g0) {
  const Stand stand = standOf(robot);
  const std::size_t K = robot.legs.size();
  Plan plan;
  for (int i = 0; i <= N; ++i) {
    plan.time.push_back(i * h);
    plan.com.push_back(stand.com);
    plan.lin_mom.push_back(Eigen::Vector3d::Zero());
    plan.ang_mom.push_back(Eigen::Vector3d::Zero());
  }
  for (int i = 0; i < N; ++i) {
    plan.step.push_back(h);
    plan.contact.emplace_back(K, true);
    plan.force.emplace_back(K, Eigen::Vector3d(0.0, 0.0, stand.mass * g0 / static_cast<double>(K)));
    plan.foot.push_back(stand.contact);
    plan.external_force.push_back(Eigen::Vector3d::Zero());
  }
  plan.final_foot = stand.contact;
  return plan;
}

JointSpaceOptions levelOptions(const Plan& plan, double g0) {
  JointSpaceOptions options;
  options.heading.assign(plan.com.size(), 0.0);
  options.gravity = Eigen::Vector3d(0.0, 0.0, -g0);
  return options;
}

Eigen::VectorXd configuration(const JointSpacePlan& joints, std::size_t knot) {
  Eigen::VectorXd q(7 + joints.q[knot].size());
  q << joints.base[knot], joints.q[knot];
  return q;
}

}  // namespace kleg::test
