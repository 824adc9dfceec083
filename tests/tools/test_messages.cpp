/// What the command line says when it refuses: usage errors, files that are
/// not scenarios, `--set` items, plots that cannot be drawn. Every refusal is
/// one line starting `kleg:` and exits 2; the slowest inputs to refuse are
/// refused quickly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_kleg.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const std::string kTrot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";

/// Exit 2, one line on stderr that starts with `start` (after "kleg: ") and
/// holds `part`, nothing on stdout.
void expectRefusal(const RunResult& run, const std::string& start, const std::string& part = "") {
  EXPECT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.output();
  const std::vector<std::string> err = lines(run.err);
  ASSERT_EQ(err.size(), 1u) << run.err;
  EXPECT_EQ(err[0].rfind("kleg: " + start, 0), 0u) << err[0];
  EXPECT_NE(err[0].find(part), std::string::npos) << err[0] << "\n  expected " << part;
  EXPECT_EQ(run.out, "");
}

TEST(Messages, UsageErrorsAreOneLineWithThePrefix) {
  const std::vector<std::vector<std::string>> usages = {
      {}, {"check"}, {"frobnicate"}, {"check", kTrot, "--bogus"}, {"plan", "--out"}};
  for (const std::vector<std::string>& arguments : usages) {
    std::string shown;
    for (const std::string& a : arguments) shown += " " + a;
    SCOPED_TRACE("kleg" + shown);
    expectRefusal(launchKleg(arguments), "", "--help");
  }
}

TEST(Messages, AnUnknownCommandIsNamed) {
  expectRefusal(launchKleg({"frobnicate", kTrot}), "unknown command 'frobnicate'; the commands are plan, compare, mpc, check");
  expectRefusal(launchKleg({"plann", kTrot}), "unknown command 'plann' (did you mean plan?); the commands are plan");
  expectRefusal(launchKleg({"help", "plann"}), "help: unknown command 'plann' (did you mean plan?)");
}

TEST(Messages, ReplanningRefusesOptimizedDurations) {
  const std::string timed = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot_timed.yaml";
  const fs::path out = fs::temp_directory_path() / "kleg_messages_mpc_timed";
  fs::remove_all(out);
  expectRefusal(launchKleg({"mpc", timed, "--out", out.string()}), "mpc: ", "gait.optimize_durations");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Messages, HelpIsStillHelp) {
  const RunResult run = launchKleg({"--help"});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_GT(lines(run.out).size(), 5u) << run.out;
}

class MessageFiles : public testing::Test {
 protected:
  void SetUp() override { folder_ = freshFolder("kleg_messages"); }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(folder_ / name, std::ios::binary) << text;
    return folder_ / name;
  }
  fs::path folder_;
};

TEST_F(MessageFiles, AFolderGivenAsTheScenarioIsCalledAFolder) {
  expectRefusal(launchKleg({"check", folder_.string()}), folder_.string() + ": ", "is a directory");
}

TEST_F(MessageFiles, ASymbolicLinkLoopSaysSo) {
  fs::create_symlink(folder_ / "b.yaml", folder_ / "a.yaml");
  fs::create_symlink(folder_ / "a.yaml", folder_ / "b.yaml");
  expectRefusal(launchKleg({"check", (folder_ / "a.yaml").string()}), (folder_ / "a.yaml").string() + ": ",
                "too many levels of symbolic links");
}

TEST(Messages, AnEndlessDeviceIsRefusedAtOnce) {
  const RunResult run = launchKleg({"check", "/dev/zero"});
  expectRefusal(run, "/dev/zero: ", "not a regular file");
  EXPECT_LT(run.seconds, 2.0);
}

TEST(Messages, SetItemsAreBlamedOnTheCommandLine) {
  expectRefusal(launchKleg({"check", kTrot, "--set", "robot.masss=1"}), "--set robot.masss: robot.masss: ",
                "unknown key");
  expectRefusal(launchKleg({"check", kTrot, "--set", "robot.mass.=1"}), "--set robot.mass.: ", "empty");
  expectRefusal(launchKleg({"check", kTrot, "--set", "robot.mass=1\n---\n2"}), "--set robot.mass: ", "document");
  expectRefusal(launchKleg({"check", kTrot, "--set", "robot.legs.0={name: LF}"}), "--set robot.legs.0: ",
                "robot.legs[0].nominal");
}

TEST_F(MessageFiles, APlotThatCannotBeDrawnSaysWhy) {
  // A solution kleg plot accepts, since it reads and checks it before it draws.
  const fs::path plan = folder_ / "plan";
  ASSERT_EQ(launchKleg({"plan", kTrot, "--out", plan.string(), "--no-plots", "--quiet"}).exit_status, 0);
  const fs::path solution = plan / "solution.json";
  RunOptions options;
  options.environment = {"KLEG_PYTHON=/bin/false"};
  expectRefusal(launchKleg({"plot", solution.string(), "--out", (folder_ / "plots").string()}, options), "plot");
}

TEST_F(MessageFiles, AFileNameThatIsNotUtf8NamesThePlanInUtf8) {
  const fs::path scenario = write("caf\xe9.yaml", smallTrot(0.1));
  const RunResult run =
      launchKleg({"plan", scenario.string(), "--out", (folder_ / "out").string(), "--no-plots", "--quiet"});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(readText(folder_ / "out" / "solution.json").find("\"scenario\": \"caf?\""), std::string::npos);
}

/// `kleg check` on `path` refuses it (one line naming `part`) within `seconds`:
/// far above the second a linear check takes under sanitizers on a loaded
/// machine, far below the minutes a quadratic one takes.
double expectQuickRefusal(const fs::path& path, const std::string& part, double seconds = 30.0) {
  const RunResult run = launchKleg({"check", path.string()});
  expectRefusal(run, "", part);
  EXPECT_LT(run.seconds, seconds) << path;
  std::printf("  %-28s refused in %.3f s\n", path.filename().c_str(), run.seconds);
  return run.seconds;
}

/// The robot and task of a small scenario, with `rest` after them.
std::string smallScenario(const std::string& rest) {
  return quadrupedRobot() + "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\n" + rest;
}

/// A small scenario on a heightmap from `file`.
std::string onHeightmap(const std::string& file, double resolution) {
  return smallScenario("environment: {terrain: {type: heightmap, file: " + file +
                       ", resolution: " + std::to_string(resolution) +
                       "}}\ngait: {dt: 0.1, phases: [{type: stance, duration: 0.2}]}\n");
}

TEST_F(MessageFiles, TheLargestInputsAreRefusedQuickly) {
  // A scenario file of 1 MiB + 1 and a heightmap of 64 MiB + 1 (sparse).
  fs::resize_file(write("big.yaml", ""), (1 << 20) + 1);
  expectQuickRefusal(folder_ / "big.yaml", "1048576");
  fs::resize_file(write("big.csv", ""), (64ULL << 20) + 1);
  expectQuickRefusal(write("big_heightmap.yaml", onHeightmap("big.csv", 0.1)), "67108864");

  // 50 001 phases by alias, in under 1 MiB.
  std::string phases = "gait:\n  dt: 0.01\n  phases:\n    - &p {type: stance, duration: 0.01}\n";
  for (int k = 1; k <= 50000; ++k) phases += "    - *p\n";
  expectQuickRefusal(write("phases.yaml", smallScenario(phases)), "gait.phases");

  // A 60 000-vertex polygon in under 1 MiB.
  std::string polygon = "environment:\n  no_go:\n    - polygon: [";
  for (int k = 0; k < 60000; ++k) {
    const double a = 2.0 * M_PI * k / 60000;
    char vertex[48];
    std::snprintf(vertex, sizeof vertex, "%s[%.5g,%.5g]", k ? "," : "", 2 + std::cos(a), 3 + std::sin(a));
    polygon += vertex;
  }
  polygon += "]\nplanner: {enabled: true}\ngait: {dt: 0.1, phases: [{type: stance, duration: 0.2}]}\n";
  ASSERT_LT(polygon.size(), 1u << 20);
  expectQuickRefusal(write("polygon.yaml", smallScenario(polygon)), "environment.no_go[0].polygon");

  // A CSV heightmap of one row more than 2048 × 2048 samples.
  {
    std::ofstream csv(folder_ / "many.csv");
    std::string row;
    for (int c = 0; c < 2048; ++c) row += c ? ",0" : "0";
    for (int r = 0; r < 2049; ++r) csv << row << "\n";
  }
  expectQuickRefusal(write("many_samples.yaml", onHeightmap("many.csv", 0.01)), "4194304 samples");

  // Lists nested 100 000 deep.
  expectQuickRefusal(write("deep.yaml", "name: " + std::string(100000, '[') + std::string(100000, ']') + "\n"),
                     "nested more than 32 levels");
}

}  // namespace
}  // namespace kleg::test
