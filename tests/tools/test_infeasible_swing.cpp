/// A swing whose box cannot hold a path over a step is reported, not drawn
/// through it: tests/corpus/infeasible_tall_step.yaml (a 17.5 cm step, 3 cm
/// of clearance, a box 0.20 m tall) through the kleg binary.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kTallStep = std::string(KLEG_SOURCE_DIR) + "/tests/corpus/infeasible_tall_step.yaml";

/// Whether `leg` is in the air at `time` by solution.json's contact table.
bool inTheAir(const json& s, const std::string& leg, double time) {
  const std::vector<std::string> legs = s["legs"].get<std::vector<std::string>>();
  const auto at = std::find(legs.begin(), legs.end(), leg);
  if (at == legs.end()) return false;
  const int knot = static_cast<int>(std::lround(time / s["dt"].get<double>()));
  const json& contact = s["contact"];
  if (knot <= 0 || knot >= static_cast<int>(contact.size())) return false;
  return !contact[static_cast<std::size_t>(knot)][static_cast<std::size_t>(at - legs.begin())].get<bool>();
}

TEST(InfeasibleSwing, ATallStepIsReportedWithTheLegAndTheTimeOfTheSwing) {
  const fs::path out = freshFolder("kleg_infeasible_swing");
  const RunResult run = launchKleg({"plan", kTallStep, "--out", out.string(), "--no-plots", "--quiet"});
  ASSERT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 1) << run.output();
  const json s = readJson(out / "solution.json");
  EXPECT_EQ(s["converged"].get<bool>(), false);
  EXPECT_NE(s["status"].get<std::string>(), "converged");
  EXPECT_NE(s["status"].get<std::string>(), "acceptable");
  EXPECT_NE(run.out.find("NOT CONVERGED"), std::string::npos) << run.out;
  // The swing clearance is blamed by the diagnosis, on legs in the air in
  // its time range: the elastic problem starts from the guess, so this does
  // not depend on where the failed solve ended.
  bool blamed = false;
  for (const json& d : s["diagnosis"]) {
    if (d["family"].get<std::string>() != "swing clearance") continue;
    const double start = d["t_start"].get<double>(), end = d["t_end"].get<double>();
    for (const std::string& leg : d["legs"].get<std::vector<std::string>>()) {
      bool airborne = false;
      for (double t = start; t <= end + 1e-9; t += s["dt"].get<double>()) airborne = airborne || inTheAir(s, leg, t);
      EXPECT_TRUE(airborne) << leg << " " << d.dump();
    }
    EXPECT_NE(run.out.find("the swing clearance rows of "), std::string::npos) << run.out;
    blamed = true;
  }
  EXPECT_TRUE(blamed) << s["diagnosis"].dump();
  // The written plan is the diagnosis's elastic optimum, so its violated
  // rows are the swing's too: each of a leg in the air, named with its time
  // on the console.
  bool named = false;
  for (const json& v : s["violations"]) {
    const std::string block = v["block"].get<std::string>();
    if (block != "swing clearance" && block != "swing reachability") continue;
    ASSERT_FALSE(v["leg"].is_null()) << v.dump();
    const std::string leg = v["leg"].get<std::string>();
    const double time = v["time"].get<double>();
    EXPECT_TRUE(inTheAir(s, leg, time)) << v.dump();
    EXPECT_NE(run.out.find("  " + block + " " + leg + ", phase "), std::string::npos) << run.out;
    named = true;
  }
  EXPECT_TRUE(named) << s["violations"].dump();
  fs::remove_all(out);
}

TEST(InfeasibleSwing, DrawnSwingsOverTheSameStepConverge) {
  // Standing, the feet fit the box: what the optimized swings refuse is the swing.
  const fs::path out = freshFolder("kleg_infeasible_swing_drawn");
  const RunResult run = launchKleg(
      {"plan", kTallStep, "--set", "robot.swing=drawn", "--out", out.string(), "--no-plots", "--quiet"});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_EQ(readJson(out / "solution.json")["converged"].get<bool>(), true);
  fs::remove_all(out);
}

}  // namespace
}  // namespace kleg::test
