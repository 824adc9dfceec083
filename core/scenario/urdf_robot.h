#pragma once
/// A robot given by its URDF (scenario key robot.urdf, docs/robots.md): the
/// keys as written, what is derived from the file, and the hook through
/// which the layer that reads URDF files (tools/robot) derives it. Core sees
/// no URDF library: a build without that layer refuses robot.urdf.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kleg {

/// robot.legs[i] of a URDF robot: the foot's frame, and what overrides the
/// derived values.
struct UrdfLeg {
  std::string name;
  std::string frame;  ///< the URDF frame (link or fixed joint) of the foot
  std::optional<Eigen::Vector3d> range;     ///< [m]
  std::optional<double> max_normal_force;   ///< [N]
  std::optional<double> foot_radius;        ///< [m]
};

struct UrdfRobot {
  /// The URDF: a path resolved against the scenario's folder, or a
  /// package://NAME/rest URI, which the robot layer resolves as ROS does.
  std::string urdf;
  std::string base;  ///< the floating base link; empty: the URDF's root link
  /// robot.stand as joint angles [rad], by joint name; empty when the stand
  /// is an SRDF group_state (srdf, srdf_config).
  std::map<std::string, double> stand;
  std::string srdf;         ///< resolved like urdf; empty unless the stand comes from it
  std::string srdf_config;  ///< the group_state's name
  double joint_margin = 0.05;                        ///< [rad]
  Eigen::Vector3d reach_aspect{1.5, 1.0, 1.0};      ///< shape of the derived reach box
  std::vector<UrdfLeg> legs;                         ///< index order, as robot.legs
};

/// One leg as derived (docs/robots.md), overrides applied.
struct DerivedLeg {
  std::string name;
  std::string frame;
  Eigen::Vector3d nominal = Eigen::Vector3d::Zero();  ///< contact point − c_s, base frame [m]
  Eigen::Vector3d range = Eigen::Vector3d::Zero();    ///< half-widths of the reach box [m]
  /// s, the largest reach scale whose box s · reach_aspect the leg's IK
  /// reaches (before the CoM shift is taken off); 0 when range is given.
  double reach_scale = 0.0;
  double max_normal_force = 0.0;  ///< [N]; infinite when no joint of the leg has an effort limit
  double foot_radius = 0.0;       ///< [m]
};

/// What a URDF robot gives the centroidal model, at q_s with the base at the identity.
struct DerivedRobot {
  double mass = 0.0;                                 ///< [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< I_b about c_s, base frame [kg m²]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     ///< c_s in the base frame [m]
  double nominal_height = 0.0;                       ///< c_s^z − mean contact height [m]
  std::vector<DerivedLeg> legs;
  std::string urdf_path;    ///< the file read (package:// resolved)
  std::string urdf_sha256;  ///< of the URDF's bytes, hex
};

/// A fault in a URDF robot: the scenario key it belongs to
/// ("robot.legs[2].frame") and a message that names the URDF element
/// (`joint 'FR_knee'`) when the fault lies in the file, so that the loader
/// can name file, line, key and element.
class UrdfRobotError : public std::runtime_error {
 public:
  UrdfRobotError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Derives a URDF robot; `friction` is μ (environment.friction), which
/// shapes max_normal_force. Throws UrdfRobotError.
using RobotDerivation = std::function<DerivedRobot(const UrdfRobot& robot, double friction)>;

/// Installs the derivation the scenario loader calls for robot.urdf (the
/// robot layer's; set once, before scenarios load). An empty one removes it.
void setRobotDerivation(RobotDerivation derivation);
/// The derivation installed, empty when none is.
const RobotDerivation& robotDerivation();

}  // namespace kleg
