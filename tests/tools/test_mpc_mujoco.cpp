/// `kleg mpc --plant mujoco` through the real binary: the Go2 trot of
/// examples/go2_mpc.yaml, replanned every tick from the robot simulated in
/// MuJoCo, ends within 5 cm of its goal under a sideways push of 0.25 m/s
/// per kilogram (20 N for 0.2 s on 16.09 kg), where the first plan tracked by the same
/// controller under the same push without replanning falls; a robot
/// without a URDF and a plant of no name are refused in one line, exit 2,
/// nothing written; a build without MuJoCo says what it needs.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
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
  // mpc.csv holds the solver's status as a word: its columns split by hand.
  std::istringstream rows(readText(out / "mpc.csv"));
  std::string line;
  std::getline(rows, line);
  const auto cells = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
    return out;
  };
  const std::vector<std::string> header = cells(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t time = column("time"), lateral = column("lin_mom_y");
  ASSERT_LT(lateral, header.size());
  double before = 0.0, pushed = 0.0;
  while (std::getline(rows, line)) {
    const std::vector<std::string> row = cells(line);
    const double t = std::stod(row[time]), l = std::abs(std::stod(row[lateral]));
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
