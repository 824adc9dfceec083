#pragma once
/// package://NAME/rest, resolved as ROS resolves it, so that a scenario can
/// name example-robot-data's files the way their URDFs name their meshes.
/// The planner (robot.urdf) and the viewer (the URDF's meshes) both resolve
/// through it.

#include <string>

namespace kleg {

/// Whether `path` is a package:// URI.
bool isPackageUri(const std::string& path);

/// The file a package:// URI names: the first of DIR/NAME/rest (or
/// DIR/rest when DIR's own name is NAME) for each DIR of ROS_PACKAGE_PATH,
/// PREFIX/share/NAME/rest for each PREFIX of AMENT_PREFIX_PATH, then
/// `default_share`/NAME/rest (unless `default_share` is empty) that is a
/// file. Empty when none is, with `problem` saying where it looked.
std::string resolvePackageUri(const std::string& uri, const std::string& default_share, std::string& problem);

}  // namespace kleg
