#pragma once
/// robot.urdf as a file on this machine.

#include <string>

namespace kleg {

/// A path as written, or the file a package:// URI names (core's
/// resolvePackageUri, with the share folder tools/install-deps.sh fills,
/// .venv's cmeel.prefix/share, last). Throws UrdfRobotError at `key` when no
/// file is found, naming where it looked.
std::string resolvePackagePath(const std::string& path, const std::string& key);

}  // namespace kleg
