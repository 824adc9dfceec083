/// libFuzzer target for the other inputs a user hands kleg. The first byte
/// chooses what the rest is (its value modulo 3, so '0', '1', '2' in a seed):
///   0  a CSV heightmap, read and made into a terrain that is then queried
///   1  a PGM heightmap, likewise
///   2  --set items separated by NUL bytes, applied to a small scenario that
///      is then loaded, assembled and evaluated (fuzz_support.h)
/// Bad input must end as an InputError.
///
///   build-fuzz/tools/fuzz/fuzz_inputs CORPUS_DIR -max_total_time=20
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "kleg/core/terrain/height_grid_file.h"
#include "kleg/core/terrain/heightmap_terrain.h"

namespace {

constexpr std::size_t kMaxInputBytes = 16384;

/// A quadruped trotting 0.3 m, the scenario the --set items change.
const char* const kBaseScenario =
    "robot:\n"
    "  mass: 30.0\n"
    "  nominal_height: 0.45\n"
    "  legs:\n"
    "    - &leg {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
    "    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
    "    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
    "    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}\n"
    "environment: {friction: 0.7, terrain: {type: flat}}\n"
    "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\n"
    "gait:\n"
    "  dt: 0.05\n"
    "  phases:\n"
    "    - {type: stance, duration: 0.2}\n"
    "    - {type: support, legs: [0, 3], duration: 0.3}\n"
    "    - {type: support, legs: [1, 2], duration: 0.3}\n"
    "    - {type: stance, duration: 0.2}\n";

const std::string kDataDir = KLEG_FUZZ_DATA_DIR;

void heightmap(const std::string& data, const std::string& name) {
  const kleg::GridSamples samples = kleg::parseGridSamples(data, kDataDir + "/" + name, "environment.terrain.file");
  kleg::HeightGrid grid;
  grid.rows = samples.rows;
  grid.cols = samples.cols;
  grid.resolution = 0.1;
  grid.heights = samples.values;
  if (samples.format == kleg::GridSamples::Format::pgm)
    for (double& h : grid.heights) h *= 1e-3;
  const kleg::HeightmapTerrain terrain(std::move(grid));
  // Inside, on the border and outside the grid.
  for (const double x : {-0.05, 0.0, 0.07, 0.1 * samples.cols, 1e3})
    for (const double y : {-0.05, 0.0, 0.13, 0.1 * samples.rows}) {
      (void)terrain.height(x, y);
      (void)terrain.gradient(x, y);
      (void)terrain.hessian(x, y);
      (void)terrain.thirdDerivatives(x, y);
    }
}

void overrides(const std::string& data) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  for (std::size_t end; (end = data.find('\0', begin)) != std::string::npos; begin = end + 1)
    items.push_back(data.substr(begin, end - begin));
  items.push_back(data.substr(begin));
  kleg::ConfigNode root = kleg::ConfigNode::loadString(kBaseScenario, kDataDir + "/fuzz_set.yaml");
  kleg::applyOverrides(root, items);
  kleg::fuzz::loadAndAssemble(root);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > kMaxInputBytes) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: heightmap(rest, "fuzz.csv"); break;
      case 1: heightmap(rest, "fuzz.pgm"); break;
      default: overrides(rest); break;
    }
  } catch (const kleg::InputError&) {
    // The expected outcome of bad input.
  }
  return 0;
}
