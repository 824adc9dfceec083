/// `kleg mpc --plant mujoco` through the real binary: the Go2 trot of
/// examples/go2_mpc.yaml, replanned every tick from the robot simulated in
/// MuJoCo, ends within 5 cm of its goal under a sideways push of 0.25 m/s
/// per kilogram (20 N for 0.2 s on 16.09 kg), where the first plan tracked by the same
/// controller under the same push without replanning falls; the Go2 of
/// examples/go2_push.yaml steps out of a push of 1 m/s per kilogram and
/// comes back to its goal, where the open loop falls; a robot
/// without a URDF and a plant of no name are refused in one line, exit 2,
/// nothing written; a build without MuJoCo says what it needs.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/csv_table.h"
#include "support/json_file.h"
#include "support/robot_layer.h"
#include "support/run_kleg.h"
#include "support/simulate_build.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path example(const std::string& name) { return fs::path(KLEG_EXAMPLES_DIR) / name; }

/// Runs kleg mpc and checks the refusal: exit 2, one line holding each of
/// `named`, no output folder.
void expectRefused(const std::vector<std::string>& arguments, const std::vector<std::string>& named) {
  const fs::path out = freshFolder("kleg_mpc_mujoco_refused") / "out";
  std::vector<std::string> all{"mpc"};
  all.insert(all.end(), arguments.begin(), arguments.end());
  all.insert(all.end(), {"--quiet", "--no-plots", "--out", out.string()});
  const RunResult run = launchKleg(all);
  EXPECT_TRUE(run.exited) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.output();
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  for (const std::string& text : named) EXPECT_NE(run.err.find(text), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

/// mpc.csv's columns by name, each cell a number (the solver's status, a
/// word, reads as NaN).
using Columns = std::map<std::string, std::vector<double>>;
Columns mpcColumns(const fs::path& file) {
  std::istringstream rows(readText(file));
  const auto cells = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
    return out;
  };
  std::string line;
  std::getline(rows, line);
  const std::vector<std::string> header = cells(line);
  Columns columns;
  while (std::getline(rows, line)) {
    const std::vector<std::string> row = cells(line);
    for (std::size_t c = 0; c < header.size() && c < row.size(); ++c) {
      char* end = nullptr;
      const double value = std::strtod(row[c].c_str(), &end);
      columns[header[c]].push_back(end != row[c].c_str() && *end == '\0' ? value : std::nan(""));
    }
  }
  return columns;
}

class MpcMujoco : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kSimulateBuilt || !kRobotLayerBuilt) GTEST_SKIP() << "needs MuJoCo and Pinocchio (MpcMujocoWithoutMuJoCo)";
  }
};

TEST_F(MpcMujoco, ThePushedGo2RecoversToItsGoalWhereTheOpenLoopFalls) {
  // A quarter of the example's push, 1 m/s per kilogram, which the
  // simulated robot does not survive yet (docs/simulate.md).
  const fs::path out = freshFolder("kleg_mpc_mujoco") / "go2";
  const RunResult run =
      launchKleg({"mpc", example("go2_mpc.yaml").string(), "--plant", "mujoco", "--horizon", "0.4",
                  "--set", "simulation.pushes.force=[0, 20, 0]", "--quiet", "--no-plots", "--out", out.string()});
  ASSERT_TRUE(run.exited) << run.how() << run.output();
  ASSERT_NE(run.exit_status, 2) << run.output();
  const json summary = readJson(out / "mpc.json");
  const json simulated = readJson(out / "simulate.json");
  EXPECT_EQ(summary["plant"], "mujoco");
  EXPECT_FALSE(simulated["mujoco_version"].get<std::string>().empty());
  EXPECT_EQ(summary["ticks"].get<int>(), 120) << "every tick of the 2.4 s plan ran";
  EXPECT_FALSE(summary["fell"].get<bool>()) << summary.dump(2);
  EXPECT_FALSE(simulated["fell"].get<bool>());

  // The closed loop ends within 5 cm of the goal; the open loop falls.
  const double closed = summary["final_position_error"].get<double>();
  const json& open = summary["open_loop"];
  EXPECT_LT(closed, 0.05) << summary.dump(2);
  EXPECT_TRUE(open["fell"].get<bool>()) << open.dump(2);
  EXPECT_GT(open["final_position_error"].get<double>(), 0.05) << open.dump(2);

  // The state each tick is the simulated robot's: the push shows in its
  // lateral momentum, small while it trots unpushed.
  const Columns ticks = mpcColumns(out / "mpc.csv");
  ASSERT_TRUE(ticks.count("lin_mom_y"));
  double before = 0.0, pushed = 0.0;
  for (std::size_t k = 0; k < ticks.at("time").size(); ++k) {
    const double t = ticks.at("time")[k], l = std::abs(ticks.at("lin_mom_y")[k]);
    if (t < 0.99) before = std::max(before, l);
    if (t > 1.0 && t < 1.45) pushed = std::max(pushed, l);
  }
  EXPECT_LT(before, 1.0);
  EXPECT_GT(pushed, 2.0) << "the push moved the simulated robot";

  // The simulator's own report: samples at every interval, feet that carry the weight.
  const CsvTable samples = parseCsv(readText(out / "simulate.csv"));
  EXPECT_GE(samples.rows.size(), 120u);
  EXPECT_GT(simulated["settle"]["support_ratio"].get<double>(), 0.95);
  EXPECT_GT(summary["plant_seconds"]["median"].get<double>(), 0.0);
}

TEST_F(MpcMujoco, TheGo2PushedByOneMetrePerSecondPerKilogramStepsBackToItsGoal) {
  // 80.4 N for 0.2 s on 16.085 kg, quadruped_mpc's impulse per kilogram.
  const fs::path out = freshFolder("kleg_mpc_mujoco") / "go2_push";
  const RunResult run = launchKleg({"mpc", example("go2_push.yaml").string(), "--plant", "mujoco", "--horizon", "0.8",
                                    "--quiet", "--no-plots", "--out", out.string()});
  ASSERT_TRUE(run.exited) << run.how() << run.output();
  ASSERT_NE(run.exit_status, 2) << run.output();
  const json summary = readJson(out / "mpc.json");
  const json simulated = readJson(out / "simulate.json");
  EXPECT_EQ(summary["ticks"].get<int>(), 120) << "every tick of the 2.4 s plan ran";
  EXPECT_FALSE(summary["fell"].get<bool>()) << summary.dump(2);
  EXPECT_FALSE(simulated["fell"].get<bool>());
  EXPECT_TRUE(simulated["completed"].get<bool>());

  // Closed loop within 5 cm of the goal; the open loop falls, and ends
  // farther than 5 cm from it.
  const json& open = summary["open_loop"];
  EXPECT_LT(summary["final_position_error"].get<double>(), 0.05) << summary.dump(2);
  EXPECT_TRUE(open["fell"].get<bool>()) << open.dump(2);
  EXPECT_GT(open["final_position_error"].get<double>(), 0.05) << open.dump(2);

  // The push carries the robot sideways and the windows step after it: a
  // stance foot set sideways from the CoM farther than at the start by more
  // than the derived box's 0.04 m.
  const Columns ticks = mpcColumns(out / "mpc.csv");
  const std::vector<double> &com_y = ticks.at("com_y"), &momentum_y = ticks.at("lin_mom_y");
  const double mass = 16.085;
  double farthest = 0.0, fastest = 0.0, stepped = 0.0;
  for (const char* leg : {"LF", "RF", "LH", "RH"}) {
    const std::vector<double> &down = ticks.at(std::string(leg) + "_contact"), &foot_y = ticks.at(std::string(leg) + "_sy");
    ASSERT_GT(down.front(), 0.5) << leg << " stands at the start";
    const double start = foot_y.front() - com_y.front();
    for (std::size_t k = 0; k < com_y.size(); ++k)
      if (down[k] > 0.5) stepped = std::max(stepped, std::abs(foot_y[k] - com_y[k] - start));
  }
  for (std::size_t k = 0; k < com_y.size(); ++k) {
    farthest = std::max(farthest, com_y[k]);
    fastest = std::max(fastest, momentum_y[k] / mass);
  }
  EXPECT_GT(fastest, 0.5) << "m/s sideways: the push reached the simulated robot";
  EXPECT_GT(farthest, 0.1) << "m: it was carried sideways before it came back";
  EXPECT_GT(stepped, 0.05) << "m: a foot stepped beyond the derived box";
}

TEST_F(MpcMujoco, ARobotWithoutURDFIsRefused) {
  expectRefused({example("quadruped_mpc.yaml").string(), "--plant", "mujoco"}, {"quadruped_mpc.yaml", "robot.urdf"});
}

TEST(MpcPlant, APlantOfNoNameIsRefused) {
  expectRefused({example("quadruped_mpc.yaml").string(), "--plant", "bullet"}, {"--plant", "bullet"});
}

TEST(MpcMujocoWithoutMuJoCo, SaysWhatItNeeds) {
  if (kSimulateBuilt) GTEST_SKIP() << "this build has MuJoCo (MpcMujoco.*)";
  expectRefused({example("quadruped_mpc.yaml").string(), "--plant", "mujoco"}, {"--plant mujoco", "MuJoCo"});
}

}  // namespace
}  // namespace kleg::test
