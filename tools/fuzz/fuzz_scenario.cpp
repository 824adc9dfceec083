/// libFuzzer target for the scenario loader: the input is read as a scenario
/// file, then loaded, assembled and evaluated (fuzz_support.h).
///
///   tools/ci/fuzz.sh                      # build and run for a bounded time
///   build-fuzz/tools/fuzz/fuzz_scenario CORPUS_DIR -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"

namespace {

/// Longer inputs only repeat what short ones reach, more slowly.
constexpr std::size_t kMaxInputBytes = 16384;

/// Inputs are read as if they were a file here, so that relative terrain
/// files resolve to the corpus' data files (ragged.csv, truncated.pgm, ...).
const std::string kScenarioPath = std::string(KLEG_FUZZ_DATA_DIR) + "/fuzz_input.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return 0;
  try {
    kleg::fuzz::loadAndAssemble(
        kleg::ConfigNode::loadString(std::string(reinterpret_cast<const char*>(data), size), kScenarioPath));
  } catch (const kleg::InputError&) {
    // The expected outcome of bad input.
  }
  return 0;
}
