#include "kleg/tools/robot/pinocchio_robot.h"

#include <console_bridge/console.h>
#include <pinocchio/parsers/srdf.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <set>
#include <sstream>

#include "kleg/core/input/error.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"
#include "kleg/tools/robot/package_path.h"

namespace kleg {
namespace {

std::string inQuotes(const std::string& name) { return "'" + name + "'"; }

/// urdfdom says why a file is malformed through console_bridge, on stderr
/// by default: kept here instead, for the one-line error.
class ParserMessages : public console_bridge::OutputHandler {
 public:
  ParserMessages() {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~ParserMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

/// The radius of a sphere collision geometry centred on the foot frame, in
/// the foot's own link or in a link fixed to the same joint; 0 when there is none.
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

/// A one-degree-of-freedom joint's kind in words, for a leg that must not have it.
std::string jointKind(const pinocchio::JointModel& joint) {
  if (joint.nq() == 2 && joint.nv() == 1) return "continuous (it has no position limits)";
  if (joint.nv() == 6) return "floating";
  if (joint.nv() == 3) return "planar";
  return "of " + std::to_string(joint.nv()) + " degrees of freedom";
}

LegChain legChain(const pinocchio::Model& model, const UrdfLeg& leg, std::size_t index, std::set<pinocchio::JointIndex>& taken) {
  const std::string key = "robot.legs[" + std::to_string(index) + "].frame";
  // A URDF link and the fixed joint above it share a name only rarely; a
  // body frame is what a foot usually names.
  if (!model.existFrame(leg.frame))
    throw UrdfRobotError(key, "the URDF has no frame " + inQuotes(leg.frame) + " (a link or a fixed joint)");
  LegChain chain;
  chain.name = leg.name;
  chain.foot = model.getFrameId(leg.frame);
  for (pinocchio::JointIndex j = model.frames[chain.foot].parentJoint; j > 1; j = model.parents[j]) {
    const auto& joint = model.joints[j];
    const std::string& name = model.names[j];
    if (joint.nv() != 1 || joint.nq() != 1)
      throw UrdfRobotError(key, "joint " + inQuotes(name) + " in the chain of " + inQuotes(leg.frame) + " is " +
                                    jointKind(joint) + ": a leg's joints are revolute or prismatic, with limits");
    const int iq = joint.idx_q();
    if (!std::isfinite(model.lowerPositionLimit[iq]) || !std::isfinite(model.upperPositionLimit[iq]) ||
        model.lowerPositionLimit[iq] >= model.upperPositionLimit[iq])
      throw UrdfRobotError(key, "joint " + inQuotes(name) + " in the chain of " + inQuotes(leg.frame) +
                                    " has no position limits (lower < upper)");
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

Eigen::VectorXd standConfiguration(pinocchio::Model& model, const UrdfRobot& robot, const std::vector<LegChain>& legs,
                                   const std::string& srdf_text) {
  Eigen::VectorXd q = pinocchio::neutral(model);
  if (!robot.srdf.empty()) {
    try {
      std::istringstream srdf(srdf_text);
      pinocchio::srdf::loadReferenceConfigurationsFromXML(model, srdf, false);
    } catch (const std::exception& e) {
      std::string why = e.what();
      why = why.substr(0, why.find('\n'));
      throw UrdfRobotError("robot.stand.srdf", "cannot read the SRDF " + robot.srdf + ": " + why);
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
  const std::string key = robot.srdf.empty() ? "robot.stand" : "robot.stand.config";
  for (const LegChain& leg : legs)
    for (std::size_t k = 0; k < leg.joints.size(); ++k) {
      const int iq = leg.q_index[k];
      if (q[iq] < model.lowerPositionLimit[iq] || q[iq] > model.upperPositionLimit[iq])
        throw UrdfRobotError(key, "joint " + inQuotes(model.names[leg.joints[k]]) + " stands at " +
                                      quantityText(q[iq], "rad") + ", outside its limits [" +
                                      quantityText(model.lowerPositionLimit[iq]) + ", " +
                                      quantityText(model.upperPositionLimit[iq]) + "]");
    }
  q.head<7>() << 0, 0, 0, 0, 0, 0, 1;  // the base at the identity
  return q;
}

}  // namespace

std::string readRobotFile(const std::string& written, const std::string& key, std::string& path) {
  path = resolvePackagePath(written, key);
  const InputFile file = readInputFile(path, limits::kRobotFileBytes);
  if (!file.problem.empty()) throw UrdfRobotError(key, path + " " + file.problem);
  return file.text;
}

PinocchioRobot loadPinocchioRobot(const UrdfRobot& robot, const std::string& urdf_text, const std::string& srdf_text) {
  urdf::ModelInterfaceSharedPtr tree;
  {
    ParserMessages messages;
    tree = urdf::parseURDF(urdf_text);
    if (!tree)
      throw UrdfRobotError("robot.urdf", "not a valid URDF" + (messages.first().empty() ? "" : ": " + messages.first()));
  }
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
  result.q_stand = standConfiguration(result.model, robot, result.legs, srdf_text);
  return result;
}

PinocchioRobot loadPinocchioRobot(const UrdfRobot& robot) {
  std::string path;
  const std::string urdf = readRobotFile(robot.urdf, "robot.urdf", path);
  const std::string srdf = robot.srdf.empty() ? "" : readRobotFile(robot.srdf, "robot.stand.srdf", path);
  return loadPinocchioRobot(robot, urdf, srdf);
}

}  // namespace kleg
