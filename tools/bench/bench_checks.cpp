/// Benchmark of the pre-checks, the refusals made before assembly:
///   kleg_bench_checks [SCENARIO.yaml] [--repeats R] [--set key=value …]
/// On the loaded scenario (by default the trot, examples/quadruped_trot.yaml)
/// it times R runs of each check that needs the built gait, of the pattern
/// geometry check the gait builder makes, and of all of them together, and
/// prints the medians in microseconds beside the 1 ms they are meant to stay
/// under; and, for scale, the median of the whole load (YAML to scenario,
/// the checks at parse time included).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "kleg/core/scenario/pre_checks.h"
#include "kleg/core/scenario/reach_check.h"
#include "kleg/core/scenario/weight_support_check.h"
#include "kleg/phases/pattern_geometry.h"
#include "kleg/phases/scenario_loader.h"
#include "bench_command_line.h"
#include "bench_statistics.h"

namespace {

constexpr const char* kAbout = "The pre-checks before assembly: the median time of each and of all of them.";
constexpr double kTargetMicroseconds = 1000.0;  ///< the pre-checks' budget

/// The median wall time of `repeats` calls of `run` [µs].
double medianMicroseconds(int repeats, const std::function<void()>& run) {
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    const auto begin = std::chrono::steady_clock::now();
    run();
    samples.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
  }
  return kleg::bench::median(samples);
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::vector<std::string> overrides;
  int repeats = 1001;
  kleg::bench::CommandLine command_line("kleg_bench_checks", kAbout);
  command_line.scenario(scenario_path).repeats(repeats).overrides(overrides);
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;

  try {
    const kleg::ConfigNode root = kleg::readScenarioFile(scenario_path, overrides);
    const kleg::Scenario s = kleg::loadScenario(root);
    const kleg::ConfigNode gait = root["gait"];
    const bool pattern = gait.has("pattern");
    const auto geometry = [&] {
      if (pattern) kleg::checkPatternGeometry(gait["pattern"], s.gait.phases, s.robot);
    };
    std::string set_text;
    for (const std::string& o : overrides) set_text += " --set " + o;
    const std::string skipped = kleg::reachCheckSkipped(s);
    std::printf("kleg_bench_checks %s%s: %d intervals, %d legs, medians of %d runs%s%s\n", scenario_path.c_str(),
                set_text.c_str(), s.gait.intervalCount(), s.robot.legCount(), repeats,
                skipped.empty() ? "" : "; the reach check skipped: ", skipped.c_str());
    const std::pair<const char*, std::function<void()>> checks[] = {
        {"pushes act", [&] { kleg::checkPushesAct(s); }},
        {"moving start", [&] { kleg::checkMovingStart(s); }},
        {"weight carried", [&] { kleg::checkWeightCanBeCarried(s); }},
        {"reach at timing", [&] { kleg::checkReachAtTiming(s); }},
        {"pattern geometry", geometry},
    };
    for (const auto& [name, run] : checks) std::printf("  %-18s %10.2f us\n", name, medianMicroseconds(repeats, run));
    const double all = medianMicroseconds(repeats, [&] {
      kleg::runPreChecks(s);
      geometry();
    });
    std::printf("  %-18s %10.2f us  (target under %.0f us: %s)\n", "all pre-checks", all, kTargetMicroseconds,
                all < kTargetMicroseconds ? "met" : "missed");
    const int loads = std::max(1, repeats / 10);
    std::printf("  %-18s %10.2f us  (median of %d)\n", "whole load", medianMicroseconds(loads, [&] {
                  (void)kleg::loadScenario(root);
                }), loads);
    return all < kTargetMicroseconds ? 0 : 1;
  } catch (const kleg::InputError& e) {
    std::fprintf(stderr, "kleg_bench_checks: %s\n", e.what());
    return 2;
  }
}
