#pragma once
/// The robot layer as the front ends reach it: libkleg_robot, and Pinocchio
/// behind it, opened when a scenario first reads a URDF rather than mapped
/// at start (core/modules/module_library.h). A front end links
/// kleg_robot_module, which gives these headers and builds the library, and
/// calls the layer through this table alone: nothing of it is linked in.

#include "kleg/core/modules/module_library.h"
#include "kleg/core/scenario/urdf_robot.h"
#include "kleg/tools/robot/joint_space_pass.h"

namespace kleg {

/// libkleg_robot's entry points (robot_module.cpp), as the functions of
/// urdf_robots.h and joint_space_pass.h they are.
struct RobotModule {
  DerivedRobot (*derive)(const UrdfRobot& robot, double friction, bool* cached);
  JointSpaceOptions (*joint_space_options)(const PlanningProblem& problem);
  JointSpacePlan (*plan_in_joint_space)(const UrdfRobot& robot, const Plan& plan, const JointSpaceOptions& options);
};

/// The table; the first call opens the library. Throws ModuleError.
inline const RobotModule& robotModule() {
  static const RobotModule* const module =
      moduleFunction<const RobotModule*()>(KLEG_ROBOT_LIBRARY, "kleg_robot_module")();
  return *module;
}

/// setRobotDerivation through robotModule(): robot.urdf scenarios load from
/// now on, the first of them opening the library.
inline void installRobotModule() {
  setRobotDerivation([](const UrdfRobot& robot, double friction) {
    return robotModule().derive(robot, friction, nullptr);
  });
}

}  // namespace kleg
