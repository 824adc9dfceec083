#pragma once
/// A robot given by its URDF (scenario key robot.urdf, docs/robots.md): the
/// keys as written, before anything is derived from the file. The layer that
/// reads URDF files (tools/robot) derives the centroidal Robot from it.

#include <Eigen/Core>
#include <map>
#include <optional>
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
  std::string urdf;  ///< path of the URDF, resolved against the scenario's folder
  std::string base;  ///< the floating base link; empty: the URDF's root link
  /// robot.stand as joint angles [rad], by joint name; empty when the stand
  /// is an SRDF group_state (srdf, srdf_config).
  std::map<std::string, double> stand;
  std::string srdf;         ///< resolved path; empty unless the stand comes from it
  std::string srdf_config;  ///< the group_state's name
  double joint_margin = 0.05;                        ///< [rad]
  Eigen::Vector3d reach_aspect{1.5, 1.0, 1.0};      ///< shape of the derived reach box
  std::vector<UrdfLeg> legs;                         ///< index order, as robot.legs
};

}  // namespace kleg
