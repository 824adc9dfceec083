#pragma once
/// The scenario loader's part for robot.urdf: the keys as written, then the
/// centroidal Robot derived through the installed RobotDerivation.

#include "kleg/core/input/config_node.h"
#include "kleg/core/scenario/robot.h"
#include "kleg/core/scenario/urdf_robot.h"

namespace kleg {

/// robot.* with robot.urdf written: urdf, base, stand, joint_margin,
/// reach_aspect, swing_height and legs [{name, frame, range,
/// max_normal_force, foot_radius}]. A key that is derived (mass, inertia,
/// nominal_height, legs[i].nominal) written as well is an InputError naming
/// both keys. Paths are resolved against the scenario's folder; package://
/// URIs are kept for the robot layer.
UrdfRobot loadUrdfRobotKeys(const ConfigNode& robot);

/// Derives the robot (μ = `friction`) and the Robot the centroidal model
/// plans with: its legs' nominal and range, mass, inertia, nominal height,
/// and the legs' smallest max_normal_force (the model has one per robot).
/// A fault is an InputError at the key it names, below `robot`; without a
/// derivation installed, an InputError at robot.urdf saying what the build
/// needs.
Robot deriveRobot(const UrdfRobot& keys, double friction, const ConfigNode& robot, DerivedRobot& derived);

}  // namespace kleg
