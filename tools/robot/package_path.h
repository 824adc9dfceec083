#pragma once
/// package://NAME/rest, resolved as ROS resolves it, so that a scenario can
/// name example-robot-data's files the way their URDFs name their meshes.

#include <string>

namespace kleg {

/// A path as written, or the file a package:// URI names: the first of
/// DIR/NAME/rest (or DIR/rest when DIR's own name is NAME) for each DIR of
/// ROS_PACKAGE_PATH, PREFIX/share/NAME/rest for each PREFIX of
/// AMENT_PREFIX_PATH, then DEFAULT/NAME/rest with DEFAULT the share folder
/// tools/install-deps.sh fills (.venv's cmeel.prefix/share) that exists.
/// Throws UrdfRobotError at `key` when none does, naming where it looked.
std::string resolvePackagePath(const std::string& path, const std::string& key);

}  // namespace kleg
