/// The writers against the checked-in schemas (docs/schema): the
/// solution.json of every example (and of a warm-started and an infeasible
/// plan) and the mpc.json of a kleg mpc run match theirs; a document with a
/// key removed, a key added or a value of the wrong type does not, and the
/// fault names the key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "kleg/tools/schema/schema_check.h"
#include "support/plugin_path.h"
#include "support/run_kleg.h"
#include "support/example_scenarios.h"
#include "support/json_file.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using schema::checkAgainstSchema;

std::string faultText(const std::optional<schema::SchemaFault>& fault) {
  return fault ? fault->key + ": " + fault->message : "matches";
}

class Schemas : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = freshFolder("kleg_schemas"); }
  void TearDown() override { fs::remove_all(folder_); }

  /// The solution.json of `kleg plan SCENARIO --no-plots` with `extra` options.
  json plan(const fs::path& scenario, const std::vector<std::string>& extra = {}) {
    const fs::path out = folder_ / (scenario.stem().string() + std::to_string(runs_++));
    std::vector<std::string> arguments{"plan", scenario.string(), "--quiet", "--no-plots", "--out", out.string(),
                                       "--plugin", pluginPath("kleg_jump_phase")};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const RunResult run = launchKleg(arguments);
    EXPECT_LE(run.exit_status, 1) << scenario << ": " << run.output();
    return readJson(out / "solution.json");
  }

  /// The plan of the default example, kept for the negative cases.
  const json& trot() {
    if (trot_.is_null()) trot_ = plan(fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml");
    return trot_;
  }

  fs::path folder_;
  int runs_ = 0;
  json trot_;
};

TEST_F(Schemas, TheSolutionOfEveryExampleMatchesTheSchema) {
  const std::vector<fs::path> examples = loadableExamples();
  ASSERT_GE(examples.size(), 20u);
  bool durations = false, orientation = false, no_go = false;
  for (const fs::path& example : examples) {
    const json solution = plan(example, {"--set", kUnhurriedPlanner});
    EXPECT_EQ(faultText(checkAgainstSchema("solution", solution.dump())), "matches") << example.filename();
    durations |= solution.contains("durations");
    orientation |= solution.contains("orientation");
    no_go |= !solution["terrain"]["no_go"].empty();
  }
  // The optional keys were among them.
  EXPECT_TRUE(durations && orientation && no_go);
}

TEST_F(Schemas, AWarmStartedAndAnInfeasiblePlanMatchTheSchema) {
  const json warm =
      plan(fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml", {"--set", "solver.warm_start=point_mass"});
  ASSERT_TRUE(warm.contains("warm_start"));
  EXPECT_EQ(faultText(checkAgainstSchema("solution", warm.dump())), "matches");
  const json infeasible = plan(fs::path(KLEG_SOURCE_DIR) / "tests/corpus/infeasible_flight.yaml");
  ASSERT_FALSE(infeasible["violations"].empty());
  EXPECT_EQ(faultText(checkAgainstSchema("solution", infeasible.dump())), "matches");
}

TEST_F(Schemas, TheMpcSummaryMatchesTheSchema) {
  const fs::path out = folder_ / "mpc";
  const RunResult run = launchKleg({"mpc", KLEG_EXAMPLES_DIR "/quadruped_mpc.yaml", "--quiet", "--no-plots", "--out",
                                    out.string()});
  ASSERT_LE(run.exit_status, 1) << run.output();
  const std::string summary = readText(out / "mpc.json");
  EXPECT_EQ(faultText(checkAgainstSchema("mpc", summary)), "matches");
  json broken = json::parse(summary);
  broken["open_loop"].erase("max_drift");
  EXPECT_EQ(faultText(checkAgainstSchema("mpc", broken.dump())), "open_loop.max_drift: missing");
}

TEST_F(Schemas, AMissingKeyIsNamed) {
  for (const char* key : {"problem", "violations", "terrain", "dt", "reference", "max_normal_force"}) {
    json broken = trot();
    broken.erase(key);
    EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), std::string(key) + ": missing");
  }
  json broken = trot();
  broken["terrain"]["samples"].erase("height");
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "terrain.samples.height: missing");
  broken = trot();
  broken["footholds"][2].erase("desired");
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "footholds[2].desired: missing");
}

TEST_F(Schemas, AValueOfTheWrongTypeIsNamed) {
  json broken = trot();
  broken["iterations"] = "3";
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "iterations: must be a whole number");
  broken = trot();
  broken["max_normal_force"] = "800";
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "max_normal_force: must be a number or null");
  broken = trot();
  broken["com"][4][1] = true;
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "com[4][1]: must be a number");
  broken = trot();
  broken["contact"][0][3] = 1;
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "contact[0][3]: must be true or false");
  broken = trot();
  broken["footholds"][1]["position"].push_back(0.0);
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "footholds[1].position: expected an array of 3");
  broken = trot();
  broken["status"] = "fine";
  EXPECT_NE(faultText(checkAgainstSchema("solution", broken.dump())).find("status: must be one of converged, "),
            std::string::npos);
  broken = trot();
  broken["dt"] = 0.0;
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "dt: must be above 0");
}

TEST_F(Schemas, TheNumbersADivergedSolveLeavesNotFiniteAreNull) {
  // nlohmann-json writes a NaN or an infinity as null: a solve that diverged
  // still writes a solution.json the schema, and so kleg view, accept.
  json diverged = trot();
  diverged["status"] = "diverged";
  diverged["converged"] = false;
  for (const char* key : {"objective", "max_violation", "resimulation_error"}) diverged[key] = nullptr;
  EXPECT_EQ(faultText(checkAgainstSchema("solution", diverged.dump())), "matches");
  diverged["objective"] = "nan";
  EXPECT_EQ(faultText(checkAgainstSchema("solution", diverged.dump())), "objective: must be a number or null");
}

TEST_F(Schemas, AKeyTheSchemaDoesNotKnowIsNamed) {
  json broken = trot();
  broken["comment"] = "added";
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "comment: not a key the schema knows");
  broken = trot();
  broken["problem"]["extra"] = 1;
  EXPECT_EQ(faultText(checkAgainstSchema("solution", broken.dump())), "problem.extra: not a key the schema knows");
}

TEST(SchemaCheck, TextThatIsNotJsonIsAFaultOfTheWholeDocument) {
  const auto fault = checkAgainstSchema("solution", "{\"time\": [0,");
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->key, "");
  EXPECT_NE(fault->message.find("not valid JSON"), std::string::npos) << fault->message;
  EXPECT_THROW(schema::schemaText("trajectory"), std::invalid_argument);
}

}  // namespace
}  // namespace kleg::test
