#pragma once
/// Whether this build reads robots from their URDF (the robot layer, built
/// where Pinocchio is), and which scenario files need it: a build without it
/// refuses those with one line saying what it needs.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace kleg::test {

#ifdef KLEG_TEST_ROBOT_LAYER
inline constexpr bool kRobotLayerBuilt = true;
#else
inline constexpr bool kRobotLayerBuilt = false;
#endif

/// Whether the scenario gives its robot by its URDF (`urdf:` under `robot:`).
inline bool givesUrdfRobot(const std::filesystem::path& scenario) {
  std::ifstream in(scenario);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str().find("\n  urdf:") != std::string::npos;
}

/// Whether this build can load the scenario.
inline bool loadableHere(const std::filesystem::path& scenario) {
  return kRobotLayerBuilt || !givesUrdfRobot(scenario);
}

}  // namespace kleg::test
