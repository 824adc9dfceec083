/// `kleg mpc --horizon` and `--rate`: a value out of its range is refused
/// before anything is solved or written, in one line that names the option
/// and the value as written, with exit status 2; the edges of each range
/// are taken.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// On the 1 s small trot at dt 0.05.
class MpcOptions : public SmallTrotFolder {
 protected:
  RunResult mpc(const std::string& option, const std::string& value) const {
    return launchKleg({"mpc", scenario_, option, value, "--out", (folder_ / "out").string(), "--quiet", "--no-plots"});
  }

  /// Exit 2 and one line "kleg: mpc: OPTION VALUE: ..." holding `why`, nothing written.
  void expectRefused(const std::string& option, const std::string& value, const std::string& why) const {
    SCOPED_TRACE(option + " '" + value + "'");
    const RunResult run = mpc(option, value);
    EXPECT_TRUE(run.exited) << run.how();
    EXPECT_EQ(run.exit_status, 2) << run.output();
    const std::vector<std::string> err = lines(run.err);
    ASSERT_EQ(err.size(), 1u) << run.err;
    EXPECT_EQ(err[0].rfind("kleg: mpc: " + option + " " + value + ": ", 0), 0u) << err[0];
    EXPECT_NE(err[0].find(why), std::string::npos) << err[0];
    EXPECT_EQ(run.out, "");
    EXPECT_FALSE(fs::exists(folder_ / "out"));
  }
};

TEST_F(MpcOptions, AHorizonOutOfRangeIsRefusedWithItsValueAsWritten) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"inf", "must be a finite number of seconds"},
      {"nan", "must be a finite number of seconds"},
      {"1e10", "must be at most the plan's length, T - t_0 = 1 s"},
      {"1.05", "must be at most the plan's length"},
      {"1e-6", "must be at least one interval, gait.dt = 0.05 s"},
      {"0", "must be at least one interval"},
      {"-0.6", "must be at least one interval"},
      {"0.6s", "must be a number of seconds"},
      {"", "must be a number of seconds"},
  };
  for (const auto& [value, why] : cases) expectRefused("--horizon", value, why);
}

TEST_F(MpcOptions, ARateOutOfRangeIsRefusedWithItsValueAsWritten) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0", "must be a finite number of ticks per second above 0"},
      {"-50", "must be a finite number of ticks per second above 0"},
      {"nan", "must be a finite number of ticks per second above 0"},
      {"inf", "must be a finite number of ticks per second above 0"},
      {"0.25", "a tick (1/rate = 4 s) must be at most the plan's length, T - t_0 = 1 s"},
      {"0.5", "a tick (1/rate = 2 s) must be at most the plan's length"},
      {"1e-300", "must be at most the plan's length"},
      {"40", "a tick (1/rate = 0.025 s) must be at least one interval, gait.dt = 0.05 s"},
      {"1e300", "must be at least one interval"},
      {"15", "must be a whole number of gait.dt = 0.05 s"},
      {"20Hz", "must be a number of ticks per second"},
      {"", "must be a number of ticks per second"},
  };
  for (const auto& [value, why] : cases) expectRefused("--rate", value, why);
}

TEST_F(MpcOptions, TheEdgesOfTheRangesAreTaken) {
  // A window of the whole plan, one tick of two intervals; then one tick of the whole plan.
  for (const auto& [option, value, ticks] : {std::tuple{"--horizon", "1", 20}, std::tuple{"--rate", "10", 10},
                                             std::tuple{"--rate", "1", 1}}) {
    SCOPED_TRACE(std::string(option) + " " + value);
    fs::remove_all(folder_ / "out");
    const RunResult run = mpc(option, value);
    ASSERT_TRUE(run.exited) << run.how();
    ASSERT_LE(run.exit_status, 1) << run.output();
    const nlohmann::json summary = readJson(folder_ / "out" / "mpc.json");
    EXPECT_EQ(summary["ticks"], ticks);
  }
  // Left out: the horizon is 0.6 s and a tick one gait.dt.
  fs::remove_all(folder_ / "out");
  const RunResult run =
      launchKleg({"mpc", scenario_, "--out", (folder_ / "out").string(), "--quiet", "--no-plots"});
  ASSERT_LE(run.exit_status, 1) << run.output();
  const nlohmann::json summary = readJson(folder_ / "out" / "mpc.json");
  EXPECT_EQ(summary["horizon"], 0.6);
  EXPECT_EQ(summary["tick_seconds"], 0.05);
}

}  // namespace
}  // namespace kleg::test
