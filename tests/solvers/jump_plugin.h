#pragma once
/// The `jump` phase plugin built beside the kleg binary, which
/// examples/quadruped_jump.yaml needs.

#include <string>

namespace kleg::test {

inline std::string jumpPlugin() {
  const std::string binary = KLEG_BINARY;
  return binary.substr(0, binary.find_last_of('/')) + "/../plugins/libkleg_jump_phase.so";
}

}  // namespace kleg::test
