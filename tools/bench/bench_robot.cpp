/// The derivation of a URDF robot (docs/robots.md): its time with a cold
/// cache (median of several) and the time to read it back from the cache.
/// Default scenario: examples/go2_trot.yaml.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_command_line.h"
#include "bench_statistics.h"
#include "kleg/core/input/config_node.h"
#include "kleg/core/scenario/urdf_robot_loader.h"
#include "kleg/tools/robot/urdf_robots.h"

namespace {

constexpr const char* kAbout =
    "Deriving a robot from its URDF: cold cache against cached read (default: "
    "examples/go2_trot.yaml).";
constexpr int kColdRuns = 5;
constexpr int kCachedRuns = 50;

double secondsOf(const kleg::UrdfRobot& robot, double friction, bool expect_cached) {
  const auto start = std::chrono::steady_clock::now();
  bool cached = false;
  kleg::deriveUrdfRobot(robot, friction, &cached);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (cached != expect_cached) {
    std::fprintf(stderr, "kleg_bench_robot: the cache was %s\n", cached ? "read" : "missed");
    std::exit(1);
  }
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = std::string(KLEG_EXAMPLES_DIR) + "/go2_trot.yaml";
  kleg::bench::CommandLine command_line("kleg_bench_robot", kAbout);
  if (const int status = command_line.scenario(path).parse(argc, argv); status >= 0) return status;
  namespace fs = std::filesystem;
  const fs::path cache = fs::temp_directory_path() / ("kleg_bench_robot_" + std::to_string(::getpid()));
  ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  try {
    const kleg::ConfigNode root = kleg::ConfigNode::loadFile(path);
    const kleg::UrdfRobot robot = kleg::loadUrdfRobotKeys(root["robot"]);
    const double friction = root.has("environment") ? root["environment"].number("friction", 0.7) : 0.7;
    std::vector<double> cold, warm;
    for (int run = 0; run < kColdRuns; ++run) {
      fs::remove_all(cache);
      cold.push_back(secondsOf(robot, friction, false));
    }
    for (int run = 0; run < kCachedRuns; ++run) warm.push_back(secondsOf(robot, friction, true));
    fs::remove_all(cache);
    std::printf("%s: derivation %.3f s (median of %d, cold cache), cached read %.2f ms (median of %d)\n",
                fs::path(path).filename().c_str(), kleg::bench::median(cold), kColdRuns,
                1e3 * kleg::bench::median(warm), kCachedRuns);
  } catch (const std::exception& e) {
    fs::remove_all(cache);
    std::fprintf(stderr, "kleg_bench_robot: %s\n", e.what());
    return 2;
  }
  return 0;
}
