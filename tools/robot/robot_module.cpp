/// libkleg_robot's one entry point for the front ends (robot_module.h).

#include "kleg/tools/robot/robot_module.h"

#include "kleg/tools/robot/urdf_robots.h"

extern "C" const kleg::RobotModule* kleg_robot_module() {
  using PlanInJointSpace = kleg::JointSpacePlan (*)(const kleg::UrdfRobot&, const kleg::Plan&,
                                                    const kleg::JointSpaceOptions&);
  static const kleg::RobotModule module{&kleg::deriveUrdfRobot, &kleg::jointSpaceOptions,
                                        static_cast<PlanInJointSpace>(&kleg::planInJointSpace)};
  return &module;
}
