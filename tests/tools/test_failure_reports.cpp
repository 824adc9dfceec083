/// Failures that explain themselves, end to end: a plan that does not
/// converge names its worst violated rows (block, leg, phase, time, amount
/// and unit) on the console, in summary.txt and in solution.json's
/// `violations`, the three alike; a converged plan says its worst violation
/// is within the tolerance; summary.txt and `kleg inspect` give legs by name
/// and times in seconds.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kInfeasible = std::string(KLEG_SOURCE_DIR) + "/tests/corpus/infeasible_flight.yaml";

/// The line docs/outputs.md gives for an entry of `violations`.
std::string lineOf(const json& v, const json& solution, const std::vector<std::string>& phase_types) {
  std::string text = v["block"].get<std::string>();
  if (!v["leg"].is_null()) text += " " + v["leg"].get<std::string>();
  if (!v["phase"].is_null())
    text += ", phase " + std::to_string(v["phase"].get<int>()) + " " +
            phase_types[static_cast<std::size_t>(v["phase"].get<int>())];
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, ", t = %.4g s: %.3g", v["time"].get<double>(), v["violation"].get<double>());
  text += numbers;
  if (!v["unit"].get<std::string>().empty()) text += " " + v["unit"].get<std::string>();
  text += " (" + v["what"].get<std::string>() + ")";
  (void)solution;
  return text;
}

class FailureReports : public ::testing::Test {
 protected:
  void SetUp() override { folder_ = freshFolder("kleg_failure_reports"); }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(FailureReports, AnInfeasiblePlanNamesItsWorstRowsEverywhereAlike) {
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", kInfeasible, "--out", out.string(), "--no-plots", "--quiet"});
  ASSERT_EQ(run.exit_status, 1) << run.output();
  const json s = readJson(out / "solution.json");
  ASSERT_TRUE(s.contains("violations"));
  const json& violations = s["violations"];
  ASSERT_FALSE(violations.empty()) << s["status"];
  EXPECT_LE(violations.size(), 10u);
  // stance, flight, stance
  const std::vector<std::string> types{"stance", "flight", "stance"};
  double previous = INFINITY;
  for (const json& v : violations) {
    for (const char* key : {"block", "phase", "leg", "time", "violation", "unit", "row", "what"})
      EXPECT_TRUE(v.contains(key)) << key;
    EXPECT_GT(v["violation"].get<double>(), 1e-6);
    EXPECT_LE(v["violation"].get<double>(), previous);
    previous = v["violation"].get<double>();
    EXPECT_GE(v["time"].get<double>(), 0.0);
    EXPECT_LE(v["time"].get<double>(), 1.8);
    EXPECT_FALSE(v["unit"].get<std::string>().empty());
  }
  EXPECT_DOUBLE_EQ(violations[0]["violation"].get<double>(), s["max_violation"].get<double>());

  const std::string summary = readText(out / "summary.txt");
  EXPECT_NE(run.out.find("beyond solver.tolerance 1e-06; the worst of each block, phase and leg"), std::string::npos)
      << run.out;
  EXPECT_NE(summary.find("beyond solver.tolerance 1e-06; the worst of each block, phase and leg"), std::string::npos)
      << summary;
  for (const json& v : violations) {
    const std::string line = "  " + lineOf(v, s, types) + "\n";
    EXPECT_NE(run.out.find(line), std::string::npos) << line << "\n" << run.out;
    EXPECT_NE(summary.find(line), std::string::npos) << line << "\n" << summary;
  }
}

TEST_F(FailureReports, AnInfeasiblePlanIsTheElasticOptimumThatKeepsTheDynamics) {
  // The flight is too long for f_max: the written plan keeps the dynamics
  // (hard in the elastic problem) and misses only what the diagnosis names.
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", kInfeasible, "--out", out.string(), "--no-plots", "--quiet"});
  ASSERT_EQ(run.exit_status, 1) << run.output();
  const json s = readJson(out / "solution.json");
  ASSERT_EQ(s["status"].get<std::string>(), "infeasible");
  EXPECT_LT(s["resimulation_error"].get<double>(), 1e-5);
  std::set<std::string> named;
  for (const json& d : s["diagnosis"]) named.insert(d["family"].get<std::string>());
  const std::map<std::string, std::string> family_of{{"bounds", "normal force limit"}, {"reachability", "reach box"}};
  ASSERT_FALSE(s["violations"].empty());
  for (const json& v : s["violations"]) {
    const auto family = family_of.find(v["block"].get<std::string>());
    ASSERT_NE(family, family_of.end()) << v.dump();
    EXPECT_EQ(named.count(family->second), 1u) << v.dump() << " " << s["diagnosis"].dump();
  }
}

TEST_F(FailureReports, StoppingEarlyNamesRowsOfTheTrot) {
  const fs::path scenario = folder_ / "trot.yaml";
  std::ofstream(scenario) << "name: trot\n" << smallTrot(0.05);
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", scenario.string(), "--out", out.string(), "--no-plots", "--quiet", "--set",
                                    "solver.max_iterations=1"});
  ASSERT_EQ(run.exit_status, 1) << run.output();
  const json s = readJson(out / "solution.json");
  EXPECT_EQ(s["status"], "max_iterations");
  ASSERT_FALSE(s["violations"].empty()) << run.out;
  const std::vector<std::string> types{"stance", "support", "support", "stance"};
  for (const json& v : s["violations"]) {
    EXPECT_NE(run.out.find(lineOf(v, s, types)), std::string::npos) << run.out;
    if (!v["leg"].is_null()) {
      const std::string leg = v["leg"];
      EXPECT_TRUE(leg == "LF" || leg == "RF" || leg == "LH" || leg == "RH") << leg;
    }
  }
}

TEST_F(FailureReports, AConvergedPlanSaysItsWorstIsWithinTheTolerance) {
  const fs::path scenario = folder_ / "trot.yaml";
  std::ofstream(scenario) << "name: trot\n" << smallTrot(0.05);
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", scenario.string(), "--out", out.string(), "--no-plots", "--quiet"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json s = readJson(out / "solution.json");
  EXPECT_EQ(s["violations"], json::array());
  char line[96];
  std::snprintf(line, sizeof line, "constraints: all hold within solver.tolerance 1e-06 (worst %.3e)",
                s["max_violation"].get<double>());
  EXPECT_NE(run.out.find(line), std::string::npos) << run.out;
  EXPECT_NE(readText(out / "summary.txt").find(line), std::string::npos);
}

TEST_F(FailureReports, SummaryAndInspectNameLegsAndGiveSeconds) {
  const fs::path scenario = folder_ / "trot.yaml";
  std::ofstream(scenario) << "name: trot\n" << smallTrot(0.05);
  const fs::path out = folder_ / "out";
  ASSERT_EQ(launchKleg({"plan", scenario.string(), "--out", out.string(), "--no-plots", "--quiet"}).exit_status, 0);
  const std::string summary = readText(out / "summary.txt");
  const RunResult inspect = launchKleg({"inspect", scenario.string()});
  ASSERT_EQ(inspect.exit_status, 0) << inspect.output();
  // The second phase: support of legs 0 and 3 from 0.2 s to 0.5 s.
  for (const std::string* text : {&summary, &inspect.out}) {
    EXPECT_NE(text->find("  1  support  0.200–0.500 s  intervals [4, 10)  legs LF RH\n"), std::string::npos) << *text;
    EXPECT_NE(text->find("  3  stance   0.800–1.000 s  intervals [16, 20)  legs LF RF LH RH\n"), std::string::npos)
        << *text;
  }
  // LF stands from the start through the first support phase (0.0–0.5 s),
  // RF lands in the second (0.5 s) and stands to the end.
  EXPECT_NE(summary.find("  LF   phases 0–1, 0.000–0.500 s, intervals [0, 10): at ("), std::string::npos) << summary;
  EXPECT_NE(summary.find("  RF   phases 2–3, 0.500–1.000 s, intervals [10, 20): at ("), std::string::npos) << summary;
  EXPECT_NE(inspect.out.find("foothold LF #0  phases 0–1  0.000–0.500 s  intervals [0, 10)"), std::string::npos)
      << inspect.out;
  // Constraint blocks with the phase that added them and its time.
  EXPECT_NE(inspect.out.find("friction  phase 1 support  0.200–0.500 s  legs LF RH"), std::string::npos)
      << inspect.out;
}

TEST_F(FailureReports, TheTerrainPassSaysWhatItDidInOneLineUnlessQuiet) {
  const std::string gap = std::string(KLEG_EXAMPLES_DIR) + "/gap.yaml";
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", gap, "--out", out.string(), "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const std::string start = "terrain pass: RRTConnect found a body path of ";
  const std::size_t at = run.out.find(start);
  ASSERT_NE(at, std::string::npos) << run.out;
  const std::string line = run.out.substr(at, run.out.find('\n', at) - at);
  double length = 0.0, seconds = 0.0, largest = 0.0;
  int moved = 0, footholds = 0;
  ASSERT_EQ(std::sscanf(line.c_str(),
                        "terrain pass: RRTConnect found a body path of %lf m in %lf s; snapping moved %d of %d "
                        "footholds, at most %lf m",
                        &length, &seconds, &moved, &footholds, &largest),
            5)
      << line;
  EXPECT_NEAR(length, 1.0, 0.05);  // the example walks 1 m
  EXPECT_EQ(footholds, static_cast<int>(readJson(out / "solution.json")["footholds"].size()));
  EXPECT_GT(moved, 0);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(largest, 0.25);  // within a leg's reach
  EXPECT_NE(readText(out / "summary.txt").find(start), std::string::npos);

  const RunResult quiet = launchKleg({"plan", gap, "--out", out.string(), "--no-plots", "--quiet"});
  ASSERT_EQ(quiet.exit_status, 0) << quiet.output();
  EXPECT_EQ(quiet.out.find("terrain pass:"), std::string::npos) << quiet.out;
}

}  // namespace
}  // namespace kleg::test
