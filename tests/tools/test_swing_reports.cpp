/// What the commands print of the swing feet: `kleg plan`'s objective terms
/// name the swing term with optimized swings, and it prints the swing check
/// summary.txt holds; `kleg check` prints the initial guess's; `kleg mpc`
/// runs optimized swings to the end and prints the worst of its windows.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/json_file.h"
#include "support/run_kleg.h"
#include "support/swing_line.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const std::string kTrot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";

/// The line of `text` that starts with `start`, or "" when there is none.
std::string lineStarting(const std::string& text, const std::string& start) {
  for (const std::string& line : lines(text))
    if (line.rfind(start, 0) == 0) return line;
  return "";
}

class SwingReports : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = freshFolder("kleg_swing_reports"); }
  void TearDown() override { fs::remove_all(folder_); }

  RunResult plan(const std::string& swing) const {
    return launchKleg({"plan", kTrot, "--set", "robot.swing=" + swing, "--out", (folder_ / swing).string(),
                       "--no-plots", "--quiet"});
  }

  fs::path folder_;
};

TEST_F(SwingReports, PlanNamesTheSwingTermAndPrintsTheSwingCheckOfItsSummary) {
  const RunResult optimized = plan("optimized");
  ASSERT_EQ(optimized.exit_status, 0) << optimized.output();
  const nlohmann::json solution = readJson(folder_ / "optimized" / "solution.json");
  char term[64];
  std::snprintf(term, sizeof term, ", swing %.6g; re-simulation error", solution["objective_terms"]["swing"].get<double>());
  const std::string objective = lineStarting(optimized.out, "objective terms: ");
  EXPECT_NE(objective.find(term), std::string::npos) << objective;
  const std::string swings = lineStarting(optimized.out, "swing feet (optimized), ");
  ASSERT_FALSE(swings.empty()) << optimized.out;
  EXPECT_EQ(lineStarting(readText(folder_ / "optimized" / "summary.txt"), "swing feet "), swings);

  const RunResult drawn = plan("drawn");
  ASSERT_EQ(drawn.exit_status, 0) << drawn.output();
  EXPECT_EQ(lineStarting(drawn.out, "objective terms: ").find("swing"), std::string::npos);
  EXPECT_FALSE(lineStarting(drawn.out, "swing feet (drawn), ").empty()) << drawn.out;
}

TEST_F(SwingReports, CheckPrintsTheSwingFeetOfTheInitialGuess) {
  for (const std::string swing : {"drawn", "optimized"}) {
    const RunResult run = launchKleg({"check", kTrot, "--set", "robot.swing=" + swing});
    ASSERT_EQ(run.exit_status, 0) << run.output();
    EXPECT_FALSE(lineStarting(run.out, "initial guess: swing feet (" + swing + "), ").empty()) << run.out;
  }
}

TEST_F(SwingReports, MpcRunsOptimizedSwingsToTheEndWithEveryWindowInItsBoxes) {
  const RunResult run = launchKleg({"mpc", std::string(KLEG_EXAMPLES_DIR) + "/quadruped_mpc.yaml", "--set",
                                    "robot.swing=optimized", "--out", (folder_ / "mpc").string(), "--quiet",
                                    "--no-plots"});
  // Exit 1 only for a missed deadline, which a loaded machine may cause.
  ASSERT_TRUE(run.exited && (run.exit_status == 0 || run.exit_status == 1)) << run.how() << run.output();
  const nlohmann::json summary = readJson(folder_ / "mpc" / "mpc.json");
  EXPECT_EQ(summary["ticks"], 180);  // 3.6 s at 0.02 s a tick
  EXPECT_EQ(summary["failed_solves"], 0);
  const std::string swings = lineStarting(run.out, "swing feet (optimized), ");
  ASSERT_FALSE(swings.empty()) << run.out;
  const std::optional<SwingLineFigures> figures = swingLineFigures(swings);
  ASSERT_TRUE(figures) << swings;
  EXPECT_LE(figures->reach, 1e-6);
  EXPECT_GE(figures->clearance, -1e-6);
}

}  // namespace
}  // namespace kleg::test
