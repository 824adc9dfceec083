/// solver.warm_start: drawn: a plan with optimized swings started from the
/// plan with drawn swings, solved first to a loose tolerance. The optimized
/// plan reaches the optimum the plain start reaches (the objective to the
/// solver's tolerance), the record names the drawn solve, and without
/// optimized swings there is nothing to start from.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kleg/tools/schema/schema_check.h"
#include "support/json_file.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class DrawnStart : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = freshFolder("kleg_drawn_start"); }
  void TearDown() override { fs::remove_all(folder_); }

  /// The solution.json of `kleg plan EXAMPLE` with `sets` (each a --set).
  json plan(const std::string& example, const std::vector<std::string>& sets) {
    const fs::path out = folder_ / (example + std::to_string(runs_++));
    std::vector<std::string> arguments{"plan", std::string(KLEG_EXAMPLES_DIR) + "/" + example + ".yaml", "--quiet",
                                       "--no-plots", "--out", out.string()};
    for (const std::string& set : sets) arguments.insert(arguments.end(), {"--set", set});
    const RunResult run = launchKleg(arguments);
    EXPECT_EQ(run.exit_status, 0) << example << ": " << run.output();
    return readJson(out / "solution.json");
  }

  fs::path folder_;
  int runs_ = 0;
};

TEST_F(DrawnStart, ReachesThePlainStartsOptimumOnTheStairsAndStones) {
  for (const char* example : {"stairs", "stones_biped"}) {
    const json plain = plan(example, {"robot.swing=optimized"});
    const json started = plan(example, {"robot.swing=optimized", "solver.warm_start=drawn"});
    ASSERT_TRUE(plain["converged"].get<bool>()) << example;
    ASSERT_TRUE(started["converged"].get<bool>()) << example;
    const double f = plain["objective"].get<double>(), g = started["objective"].get<double>();
    EXPECT_LE(std::abs(g - f), 1e-6 * std::abs(f)) << example << ": " << g << " against " << f;
    // The first solve is the drawn plan's, to the loose tolerance.
    ASSERT_TRUE(started.contains("warm_start")) << example;
    const json& first = started["warm_start"];
    EXPECT_EQ(first["model"], "centroidal") << example;
    EXPECT_EQ(first["swing"], "drawn") << example;
    EXPECT_GT(first["iterations"].get<int>(), 0) << example;
    const auto fault = schema::checkAgainstSchema("solution", started.dump());
    EXPECT_FALSE(fault) << example << ": " << (fault ? fault->key + ": " + fault->message : "");
  }
}

TEST_F(DrawnStart, DrawnSwingsHaveNothingToStartFrom) {
  const json drawn = plan("quadruped_trot", {"solver.warm_start=drawn"});
  const json plain = plan("quadruped_trot", {});
  EXPECT_FALSE(drawn.contains("warm_start"));
  EXPECT_EQ(drawn["iterations"], plain["iterations"]);
  EXPECT_EQ(drawn["objective"], plain["objective"]);
}

}  // namespace
}  // namespace kleg::test
