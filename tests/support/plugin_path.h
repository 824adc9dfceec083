#pragma once
/// Where the build puts the plugins the tests load.

#include <string>

namespace kleg::test {

/// Plugins are built beside bin/: <build>/plugins/lib<name>.so.
inline std::string pluginPath(const std::string& name) {
  const std::string binary = KLEG_BINARY;
  return binary.substr(0, binary.find_last_of('/')) + "/../plugins/lib" + name + ".so";
}

}  // namespace kleg::test
