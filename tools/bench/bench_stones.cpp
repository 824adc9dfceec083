/// Benchmark of the stone search on stepping stones of growing number:
///   kleg_bench_stones [--repeats R] [--stones 10,100,1000]
/// The trot of examples/stones_trot.yaml walks over a field of M square
/// stones laid on a grid over the band x ∈ [−0.6, 2.85] m, y ∈ [−0.45, 0.45] m
/// (each 90 % of its grid cell along x and along y, planner.stone_margin a
/// tenth of its shorter side), for each M given. For each it prints the medians over R runs (CPU time) of
/// building the terrain from its YAML (overlap check included), of the whole
/// terrain pass (cells, body path, search) and of the search alone
/// (chooseStones along the pass's path). The first M is run again at the end,
/// the baseline of that run: a change of load shows as a change there.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/input/error.h"
#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/terrain/stones_terrain.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "kleg/core/terrain_pass/stone_choice.h"
#include "kleg/core/terrain_pass/terrain_pass.h"
#include "kleg/phases/scenario_loader.h"
#include "bench_command_line.h"
#include "bench_statistics.h"

namespace {

constexpr const char* kAbout = "The stone search on the trot over 10, 100 and 1000 stepping stones: medians.";

/// The median CPU time of `repeats` calls of `run` [ms]: on a shared machine
/// the wall clock also counts the time spent waiting for a core.
double medianMilliseconds(int repeats, const std::function<void()>& run) {
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    const double begin = kleg::bench::processSeconds();
    run();
    samples.push_back(1e3 * (kleg::bench::processSeconds() - begin));
  }
  return kleg::bench::median(samples);
}

/// The --set values for M stones on the band's grid: the terrain and the margin.
std::vector<std::string> fieldOf(int count) {
  const double x0 = -0.6, x1 = 2.85, y0 = -0.45, y1 = 0.45;
  const int rows = std::max(1, static_cast<int>(std::lround(std::sqrt(count * (y1 - y0) / (x1 - x0)))));
  const int columns = (count + rows - 1) / rows;
  const double cx = (x1 - x0) / columns, cy = (y1 - y0) / rows;
  const double hx = 0.45 * cx, hy = 0.45 * cy, side = 2.0 * std::min(hx, hy);
  std::ostringstream yaml;
  yaml << "{type: stones, stones: [";
  for (int k = 0; k < count; ++k) {
    const double x = x0 + (k % columns + 0.5) * cx, y = y0 + (k / columns + 0.5) * cy;
    yaml << (k ? ", " : "") << "{polygon: [[" << x - hx << ", " << y - hy << "], [" << x + hx << ", " << y - hy
         << "], [" << x + hx << ", " << y + hy << "], [" << x - hx << ", " << y + hy << "]], height: " << 0.01 * (k % 3)
         << "}";
  }
  yaml << "]}";
  return {"environment.terrain=" + yaml.str(), "planner.stone_margin=" + std::to_string(0.1 * side)};
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 11;
  std::string counts_text = "10,100,1000";
  kleg::bench::CommandLine command_line("kleg_bench_stones", kAbout);
  command_line.repeats(repeats).option("--stones", counts_text, "the numbers of stones, e.g. 10,100,1000");
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  std::vector<int> counts;
  for (std::stringstream in(counts_text); in.good();) {
    std::string item;
    std::getline(in, item, ',');
    if (!item.empty()) counts.push_back(std::stoi(item));
  }
  if (counts.empty()) return 2;
  counts.push_back(counts.front());  // the baseline, again

  const std::string path = std::string(KLEG_EXAMPLES_DIR) + "/stones_trot.yaml";
  std::printf("kleg_bench_stones %s: medians of %d runs, CPU time [ms]\n", path.c_str(), repeats);
  std::printf("  %7s %6s %12s %14s %12s %10s\n", "stones", "runs", "terrain", "terrain pass", "search", "per stone");
  try {
    for (std::size_t c = 0; c < counts.size(); ++c) {
      const std::vector<std::string> field = fieldOf(counts[c]);
      const kleg::ConfigNode root = kleg::readScenarioFile(path, field);
      const kleg::Scenario s = kleg::loadScenario(root);
      const int K = s.robot.legCount();
      const kleg::ContactSchedule schedule(kleg::phaseSpans(s.gait.phases, s.gait.dt, K), K, s.gait.intervalCount());
      const auto& stones = dynamic_cast<const kleg::StonesTerrain&>(*s.environment.terrain);
      const kleg::Seed seed = kleg::terrainPassSeed(s, schedule);
      const double build = medianMilliseconds(repeats, [&] { (void)kleg::makeTerrain(root["environment"]["terrain"]); });
      const double pass = medianMilliseconds(repeats, [&] { (void)kleg::terrainPassSeed(s, schedule); });
      const double search = medianMilliseconds(repeats, [&] { (void)kleg::chooseStones(s, schedule, *seed.path, stones); });
      std::printf("  %7zu %6zu %12.3f %14.3f %12.3f %10.5f%s\n", stones.stones().size(), schedule.runs().size(), build,
                  pass, search, search / static_cast<double>(stones.stones().size()),
                  c + 1 == counts.size() ? "  (the baseline, again)" : "");
    }
  } catch (const kleg::InputError& e) {
    std::fprintf(stderr, "kleg_bench_stones: %s\n", e.what());
    return 2;
  }
  return 0;
}
