#include "kleg/tools/robot/pinocchio_robot.h"

#include <pinocchio/parsers/srdf.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace kleg {
namespace {

std::string inQuotes(const std::string& name) { return "'" + name + "'"; }

/// The URDF's text; urdfdom's own file reader says nothing of why it failed.
std::string readUrdf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UrdfRobotError("robot.urdf", "cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The radius of a sphere collision geometry centred on the foot frame, in
/// the foot's own link or in the link that carries it; 0 when there is none.
double sphereRadiusAt(const urdf::ModelInterface& tree, const pinocchio::Model& model, pinocchio::FrameIndex foot) {
  const pinocchio::Frame& frame = model.frames[foot];
  for (const auto& [name, link] : tree.links_) {
    if (!model.existFrame(name, pinocchio::BODY)) continue;
    const pinocchio::Frame& body = model.frames[model.getFrameId(name, pinocchio::BODY)];
    if (body.parentJoint != frame.parentJoint) continue;  // not fixed to the foot's joint
    for (const auto& collision : link->collision_array) {
      if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::SPHERE) continue;
      const urdf::Vector3& p = collision->origin.position;
      const Eigen::Vector3d centre = body.placement.act(Eigen::Vector3d(p.x, p.y, p.z));
      if ((centre - frame.placement.translation()).norm() < 1e-4)
        return static_cast<const urdf::Sphere&>(*collision->geometry).radius;
    }
  }
  return 0.0;
}

LegChain legChain(const pinocchio::Model& model, const UrdfLeg& leg, std::size_t index, std::set<pinocchio::JointIndex>& taken) {
  const std::string key = "robot.legs[" + std::to_string(index) + "].frame";
  if (!model.existFrame(leg.frame))
    throw UrdfRobotError(key, "the URDF has no frame " + inQuotes(leg.frame) + " (a link or a fixed joint)");
  LegChain chain;
  chain.name = leg.name;
  chain.foot = model.getFrameId(leg.frame);
  for (pinocchio::JointIndex j = model.frames[chain.foot].parentJoint; j > 1; j = model.parents[j]) {
    const auto& joint = model.joints[j];
    const std::string& name = model.names[j];
    if (joint.nv() != 1 || joint.nq() != 1)
      throw UrdfRobotError(key, "joint " + inQuotes(name) + " in the chain of " + inQuotes(leg.frame) +
                                    " is " + (joint.nq() == 2 ? "continuous" : "not one degree of freedom") +
                                    ": a leg's joints are revolute or prismatic, with limits");
    const int iq = joint.idx_q();
    if (!std::isfinite(model.lowerPositionLimit[iq]) || !std::isfinite(model.upperPositionLimit[iq]) ||
        model.lowerPositionLimit[iq] >= model.upperPositionLimit[iq])
      throw UrdfRobotError(key, "joint " + inQuotes(name) + " in the chain of " + inQuotes(leg.frame) + " has no position limits");
    if (!taken.insert(j).second)
      throw UrdfRobotError(key, "joint " + inQuotes(name) + " is in the chain of another foot too: each foot needs a leg of its own");
    chain.joints.insert(chain.joints.begin(), j);
    chain.q_index.insert(chain.q_index.begin(), iq);
    chain.v_index.insert(chain.v_index.begin(), joint.idx_v());
  }
  if (chain.joints.empty())
    throw UrdfRobotError(key, "frame " + inQuotes(leg.frame) + " is fixed to the base: a foot needs joints between it and the base");
  return chain;
}

Eigen::VectorXd standConfiguration(pinocchio::Model& model, const UrdfRobot& robot, const std::vector<LegChain>& legs) {
  Eigen::VectorXd q = pinocchio::neutral(model);
  if (!robot.srdf.empty()) {
    try {
      pinocchio::srdf::loadReferenceConfigurations(model, robot.srdf, false);
    } catch (const std::exception& e) {
      throw UrdfRobotError("robot.stand.srdf", std::string("cannot read the SRDF: ") + e.what());
    }
    const auto found = model.referenceConfigurations.find(robot.srdf_config);
    if (found == model.referenceConfigurations.end())
      throw UrdfRobotError("robot.stand.config", "the SRDF has no group_state " + inQuotes(robot.srdf_config));
    q = found->second;
  } else {
    for (const auto& [name, angle] : robot.stand) {
      if (!model.existJointName(name) || model.getJointId(name) <= 1)
        throw UrdfRobotError("robot.stand." + name, "the URDF has no joint " + inQuotes(name));
      const auto& joint = model.joints[model.getJointId(name)];
      if (joint.nq() != 1) throw UrdfRobotError("robot.stand." + name, "joint " + inQuotes(name) + " is not one degree of freedom");
      q[joint.idx_q()] = angle;
    }
    for (const LegChain& leg : legs)
      for (pinocchio::JointIndex j : leg.joints)
        if (!robot.stand.count(model.names[j]))
          throw UrdfRobotError("robot.stand", "joint " + inQuotes(model.names[j]) + " of leg " + leg.name + " has no angle");
  }
  q.head<7>() << 0, 0, 0, 0, 0, 0, 1;  // the base at the identity
  return q;
}

}  // namespace

PinocchioRobot loadPinocchioRobot(const UrdfRobot& robot) {
  const std::string text = readUrdf(robot.urdf);
  const urdf::ModelInterfaceSharedPtr tree = urdf::parseURDF(text);
  if (!tree) throw UrdfRobotError("robot.urdf", "not a valid URDF: " + robot.urdf);
  const std::string root = tree->getRoot() ? tree->getRoot()->name : "";
  if (!robot.base.empty() && robot.base != root)
    throw UrdfRobotError("robot.base", "must be the URDF's root link " + inQuotes(root) + ", the link the floating base joins");

  PinocchioRobot result;
  try {
    pinocchio::urdf::buildModel(tree, pinocchio::JointModelFreeFlyer(), "root_joint", result.model);
  } catch (const std::exception& e) {
    throw UrdfRobotError("robot.urdf", std::string("Pinocchio cannot build a model of it: ") + e.what());
  }
  const pinocchio::Model& model = result.model;
  result.base = model.getFrameId(root, pinocchio::BODY);

  std::set<pinocchio::JointIndex> taken;
  for (std::size_t i = 0; i < robot.legs.size(); ++i) {
    LegChain chain = legChain(model, robot.legs[i], i, taken);
    chain.foot_radius = robot.legs[i].foot_radius ? *robot.legs[i].foot_radius : sphereRadiusAt(*tree, model, chain.foot);
    result.legs.push_back(std::move(chain));
  }
  // Joints of other limbs are held at q_s whatever their kind; a leg's were
  // checked above.
  for (pinocchio::JointIndex j = 2; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j)
    for (int k = 0; k < model.joints[j].nv(); ++k)
      result.joint_names.push_back(model.joints[j].nv() == 1 ? model.names[j] : model.names[j] + "_" + std::to_string(k));
  result.q_stand = standConfiguration(result.model, robot, result.legs);
  return result;
}

}  // namespace kleg
