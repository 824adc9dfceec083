#include "kleg/core/scenario/urdf_robot_loader.h"

#include <algorithm>
#include <utility>

#include "kleg/core/input/limits.h"
#include "kleg/core/scenario/leg_name.h"

namespace kleg {
namespace {

RobotDerivation& installedDerivation() {
  static RobotDerivation derivation;
  return derivation;
}

/// A file name as written: relative to the scenario's folder unless absolute
/// or a package:// URI.
std::string resolvedPath(const ConfigNode& node) {
  const std::string path = node.asText();
  if (path.empty()) node.fail("is empty; expected the path of a file");
  if (path[0] == '/' || path.rfind("package://", 0) == 0) return path;
  return node.directory() + "/" + path;
}

/// Refuses a key that robot.urdf derives, naming both.
void refuseDerived(const ConfigNode& node, const char* key, const std::string& derived_key) {
  if (node.has(key))
    node[key].fail("is derived from robot.urdf; write one of " + node.key() + "." + key + " and " + derived_key +
                   ", not both");
}

UrdfLeg loadLeg(const ConfigNode& leg, std::size_t index) {
  refuseDerived(leg, "nominal", "robot.urdf");
  leg.allowOnly({"name", "frame", "range", "max_normal_force", "foot_radius"});
  UrdfLeg l;
  l.name = legName(leg, index);
  l.frame = leg["frame"].asText();
  if (l.frame.empty()) leg["frame"].fail("is empty; expected the URDF frame (link or fixed joint) of the foot");
  if (leg.has("range")) {
    l.range = leg["range"].asVector(3, limits::kRobotSize, "m");
    if ((l.range->array() < 0.0).any()) leg["range"].fail("ranges must not be negative");
  }
  if (leg.has("max_normal_force")) l.max_normal_force = leg["max_normal_force"].positive(limits::kForce, "N");
  if (leg.has("foot_radius")) l.foot_radius = leg["foot_radius"].nonNegative(limits::kRobotSize, "m");
  return l;
}

void loadStand(const ConfigNode& stand, UrdfRobot& robot) {
  if (!stand.isMap())
    stand.fail("must map joint names to angles, as {FL_hip_joint: 0.1}, or be {srdf: PATH, config: NAME}");
  if (stand.has("srdf") || stand.has("config")) {
    stand.allowOnly({"srdf", "config"});
    robot.srdf = resolvedPath(stand["srdf"]);
    robot.srdf_config = stand["config"].asText();
    return;
  }
  for (const std::string& joint : stand.keys()) robot.stand[joint] = stand[joint].magnitude(limits::kAngle, "rad");
  if (robot.stand.empty()) stand.fail("is empty; expected the angle of every joint of the legs");
}

/// "robot.legs[2].frame" → "robot.legs.2.frame", the form ConfigNode::locate reads.
std::string dottedKey(std::string key) {
  for (std::size_t open; (open = key.find('[')) != std::string::npos;) {
    const std::size_t close = key.find(']', open);
    if (close == std::string::npos) break;
    key = key.substr(0, open) + "." + key.substr(open + 1, close - open - 1) + key.substr(close + 1);
  }
  return key;
}

}  // namespace

void setRobotDerivation(RobotDerivation derivation) { installedDerivation() = std::move(derivation); }

const RobotDerivation& robotDerivation() { return installedDerivation(); }

UrdfRobot loadUrdfRobotKeys(const ConfigNode& node) {
  for (const char* key : {"mass", "inertia", "nominal_height"}) refuseDerived(node, key, "robot.urdf");
  node.allowOnly({"urdf", "base", "stand", "joint_margin", "reach_aspect", "swing_height", "swing",
                  "swing_clearance", "legs"});
  UrdfRobot robot;
  robot.urdf = resolvedPath(node["urdf"]);
  robot.base = node.text("base", "");
  loadStand(node["stand"], robot);
  if (node.has("joint_margin")) robot.joint_margin = node["joint_margin"].nonNegative(1.0, "rad");
  if (node.has("reach_aspect")) {
    const ConfigNode aspect = node["reach_aspect"];
    robot.reach_aspect = aspect.asVector(3, limits::kRobotSize, "");
    if (!(robot.reach_aspect.array() > 0.0).all()) aspect.fail("every entry must be positive");
  }
  robot.legs = loadLegList(node["legs"], loadLeg);
  return robot;
}

Robot deriveRobot(const UrdfRobot& keys, double friction, const ConfigNode& node, DerivedRobot& derived) {
  if (!robotDerivation())
    node["urdf"].fail("this build of kleg reads no URDF: it needs Pinocchio, which tools/install-deps.sh installs "
                      "into .venv; then configure and build again");
  try {
    derived = robotDerivation()(keys, friction);
  } catch (const UrdfRobotError& e) {
    const std::string below = e.key().rfind("robot.", 0) == 0 ? e.key().substr(6) : e.key();
    throw InputError(node.locate(dottedKey(below)), e.key(), e.what());
  }
  Robot robot;
  robot.mass = derived.mass;
  robot.inertia = derived.inertia;
  robot.nominal_height = derived.nominal_height;
  for (const DerivedLeg& leg : derived.legs) {
    robot.legs.push_back({leg.name, leg.nominal, leg.range});
    robot.max_normal_force = std::min(robot.max_normal_force, leg.max_normal_force);
  }
  return robot;
}

}  // namespace kleg
