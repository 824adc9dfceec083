/// The same scenario planned twice gives the same solution.json, number for
/// number, apart from the wall-clock fields.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "support/run_kleg.h"
#include "support/example_scenarios.h"
#include "support/json_file.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// The fields that measure time rather than describe the plan.
const char* const kTimingKeys[] = {"solve_seconds", "setup_seconds"};

/// The trot, and every example that runs the terrain pass (the OMPL planner
/// is seeded, so its path must repeat too); the push when there is none.
std::vector<std::string> determinismScenarios() {
  std::vector<std::string> names{"quadruped_trot.yaml"};
  std::vector<std::string> terrain_pass;
  for (const fs::path& example : loadableExamples())
    if (readText(example).find("planner: {enabled: true") != std::string::npos)
      terrain_pass.push_back(example.filename());
  if (terrain_pass.empty()) terrain_pass.push_back("quadruped_push.yaml");
  names.insert(names.end(), terrain_pass.begin(), terrain_pass.end());
  return names;
}

nlohmann::json planOnce(const std::string& scenario, const fs::path& out) {
  const RunResult run = launchKleg({"plan", (fs::path(KLEG_EXAMPLES_DIR) / scenario).string(), "--out", out.string(),
                                 "--no-plots", "--quiet", "--set", kUnhurriedPlanner});
  EXPECT_TRUE(run.exited && run.exit_status <= 1) << scenario << ": " << run.how() << "\n" << run.err;
  nlohmann::json solution = readJson(out / "solution.json");
  for (const char* key : kTimingKeys) {
    EXPECT_TRUE(solution.contains(key)) << key;
    solution.erase(key);
  }
  return solution;
}

class Determinism : public testing::TestWithParam<std::string> {};

TEST_P(Determinism, TwoPlansGiveTheSameSolution) {
  const fs::path folder = freshFolder("kleg_determinism");
  const nlohmann::json first = planOnce(GetParam(), folder / "first");
  const nlohmann::json second = planOnce(GetParam(), folder / "second");
  if (first != second) {
    // Name the keys that differ rather than print two large documents.
    std::string differing;
    for (const auto& [key, value] : first.items())
      if (!second.contains(key) || second.at(key) != value) differing += " " + key;
    ADD_FAILURE() << GetParam() << ": solution.json differs in" << differing;
  }
  EXPECT_EQ(readText(folder / "first" / "trajectory.csv"), readText(folder / "second" / "trajectory.csv"));
  fs::remove_all(folder);
}

INSTANTIATE_TEST_SUITE_P(Examples, Determinism, testing::ValuesIn(determinismScenarios()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace kleg::test
