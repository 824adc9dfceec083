/// `kleg simulate` through the real binary: the Go2 trot planned, settled on
/// the simulated ground and tracked to its end by the joint PD baseline, with
/// figures that must hold physically, and by the whole-body QP, within the
/// bounds it promises; `kleg view` carrying the simulation over the plan, and
/// refusing one of another plan; bad solutions and options refused in
/// one line naming the file and key or the option, exit status 2, nothing
/// written; a build without MuJoCo says what it needs.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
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
#include "support/viewer_page_plans.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// simulate.csv as a header and rows of numbers.
CsvTable readCsv(const fs::path& path) { return parseCsv(readText(path)); }

/// The Go2 trot (examples/go2_trot.yaml) planned once for every test here.
class Simulate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new fs::path(freshFolder("kleg_simulate"));
    if (!kSimulateBuilt || !kRobotLayerBuilt) return;
    const RunResult plan = launchKleg({"plan", (fs::path(KLEG_EXAMPLES_DIR) / "go2_trot.yaml").string(), "--quiet",
                                       "--no-plots", "--out", (*folder_ / "go2").string()});
    planned_ = plan.exit_status == 0;
    if (!planned_) std::cerr << plan.output();
  }
  static void TearDownTestSuite() {
    fs::remove_all(*folder_);
    delete folder_;
  }
  void SetUp() override {
    if (!kSimulateBuilt || !kRobotLayerBuilt) GTEST_SKIP() << "needs MuJoCo and Pinocchio (SimulateWithoutMuJoCo)";
    ASSERT_TRUE(planned_) << "kleg plan examples/go2_trot.yaml failed";
  }

  static fs::path solution() { return *folder_ / "go2" / "solution.json"; }

  /// The Go2 solution with `edit` applied, written as `name`.
  static fs::path edited(const std::string& name, const std::function<void(json&)>& edit) {
    json solution_json = readJson(solution());
    edit(solution_json);
    const fs::path path = *folder_ / name;
    std::ofstream(path) << solution_json.dump();
    return path;
  }

  /// Runs kleg COMMAND ARGUMENTS --out OUT and checks the refusal: exit 2,
  /// one line holding each of `named`, nothing written at OUT.
  static void expectRefusedBy(const std::string& command, const std::vector<std::string>& arguments,
                              const std::vector<std::string>& named, const fs::path& out) {
    std::vector<std::string> all{command};
    all.insert(all.end(), arguments.begin(), arguments.end());
    all.insert(all.end(), {"--out", out.string()});
    const RunResult run = launchKleg(all);
    EXPECT_TRUE(run.exited) << run.how();
    EXPECT_EQ(run.exit_status, 2) << run.output();
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    for (const std::string& text : named) EXPECT_NE(run.err.find(text), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out));
  }
  static void expectRefused(const std::vector<std::string>& arguments, const std::vector<std::string>& named) {
    expectRefusedBy("simulate", arguments, named, *folder_ / "refused");
  }
  static void expectViewRefused(const std::vector<std::string>& arguments, const std::vector<std::string>& named) {
    expectRefusedBy("view", arguments, named, *folder_ / "refused.html");
  }

  /// The plan simulated by the joint PD baseline into its default folder,
  /// simulate beside the solution, once.
  static fs::path simulatedBeside() {
    const fs::path out = solution().parent_path() / "simulate";
    if (fs::exists(out / "simulate.json")) return out;
    const RunResult run = launchKleg({"simulate", solution().string(), "--controller", "pd", "--no-plots"});
    EXPECT_EQ(run.exit_status, 0) << run.output();
    return out;
  }

  static fs::path* folder_;
  static bool planned_;
};

fs::path* Simulate::folder_ = nullptr;
bool Simulate::planned_ = false;

TEST_F(Simulate, TheGo2TrotSettlesAndRunsToTheEndWithHonestFigures) {
  const fs::path out = *folder_ / "go2_simulated";
  const RunResult run = launchKleg({"simulate", solution().string(), "--controller", "pd", "--out", out.string()});
  ASSERT_TRUE(run.exited) << run.how() << run.output();
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json plan = readJson(solution());
  const json summary = readJson(out / "simulate.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_FALSE(summary["fell"].get<bool>());
  EXPECT_EQ(summary["rate"].get<double>(), 1000.0);
  EXPECT_FALSE(summary["mujoco_version"].get<std::string>().empty());
  EXPECT_EQ(summary["controller"]["name"], "joint_pd");
  EXPECT_FALSE(summary.contains("qp"));

  // Every step of the settle and of the plan was run.
  const double horizon = plan["time"].back().get<double>();
  const double settle = summary["settle"]["seconds"].get<double>();
  EXPECT_EQ(summary["steps"].get<long>(), std::lround((settle + horizon) * 1000.0));

  // The settle keeps the base above the fall threshold.
  const double start_height = plan["joints"]["base"][0][2].get<double>();
  EXPECT_GT(summary["settle"]["base_height_min"].get<double>(),
            summary["fall_height_fraction"].get<double>() * start_height);

  // While settling, the feet carry the weight: Σ f_z = m g within 5 %, as the
  // summary averages it and at each recorded instant of the settle's last 0.1 s.
  const double weight = plan["mass"].get<double>() * 9.81;
  EXPECT_NEAR(summary["settle"]["support_ratio"].get<double>(), 1.0, 0.05);
  const CsvTable csv = readCsv(out / "simulate.csv");
  const std::vector<std::string> legs = plan["legs"].get<std::vector<std::string>>();
  int settle_rows = 0;
  for (const auto& row : csv.rows) {
    if (row[0] >= 0.0) continue;
    ++settle_rows;
    if (row[0] < -0.1) continue;
    double support = 0.0;
    for (const std::string& leg : legs) {
      const int column = csv.column("force_" + leg + "_z");
      ASSERT_GE(column, 0) << leg;
      support += row[column];
    }
    EXPECT_NEAR(support, weight, 0.05 * weight) << "t = " << row[0];
  }
  EXPECT_GT(settle_rows, 0);
  // A row per knot of the plan after the settle's, the last at the horizon.
  EXPECT_EQ(csv.rows.size(), settle_rows + plan["time"].size());
  EXPECT_NEAR(csv.rows.back()[0], horizon, 1e-9);

  // The baseline's CoM error is reported, whatever it is; the final one is
  // one of the errors the maximum is taken over.
  const double com_max = summary["com_error_max"].get<double>();
  const double com_final = summary["com_error_final"].get<double>();
  EXPECT_TRUE(std::isfinite(com_max));
  EXPECT_GE(com_final, 0.0);
  EXPECT_LE(com_final, com_max + 1e-12);
  EXPECT_TRUE(std::isfinite(summary["orientation_error_max"].get<double>()));
  for (const std::string& leg : legs) EXPECT_GE(summary["slip_max"][leg].get<double>(), 0.0) << leg;
  EXPECT_FALSE(summary["stances"].empty());
  EXPECT_GE(summary["saturations"].get<long>(), 0);
  EXPECT_GT(summary["real_time_factor"].get<double>(), 0.0);
  EXPECT_NE(run.out.find("CoM error max"), std::string::npos) << run.out;
}

TEST_F(Simulate, TheWholeBodyControllerTracksTheGo2TrotWithinItsBounds) {
  const fs::path out = *folder_ / "go2_wbc";
  // The whole-body QP is the default controller.
  const RunResult run = launchKleg({"simulate", solution().string(), "--out", out.string()});
  ASSERT_TRUE(run.exited) << run.how() << run.output();
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json plan = readJson(solution());
  const json summary = readJson(out / "simulate.json");
  EXPECT_EQ(summary["controller"]["name"], "whole_body_qp") << run.output();
  EXPECT_FALSE(summary["fell"].get<bool>()) << run.output();
  EXPECT_TRUE(summary["completed"].get<bool>());

  // The CoM within 3 cm of the plan at every step; each stance's foot
  // within 1 cm of where it touched down, and every stance touched.
  EXPECT_LT(summary["com_error_max"].get<double>(), 0.03) << run.output();
  EXPECT_LE(summary["com_error_final"].get<double>(), summary["com_error_max"].get<double>() + 1e-12);
  ASSERT_FALSE(summary["stances"].empty());
  for (const json& stance : summary["stances"]) {
    EXPECT_TRUE(stance["touched"].get<bool>()) << stance.dump();
    EXPECT_LT(stance["slip"].get<double>(), 0.01) << stance.dump();
  }
  EXPECT_TRUE(std::isfinite(summary["orientation_error_max"].get<double>()));

  // A QP at every step of the plan (the settle is the joint PD's), each
  // failure counted; its timings ordered.
  const json& qp = summary["qp"];
  const double horizon = plan["time"].back().get<double>();
  EXPECT_EQ(qp["solves"].get<long>(), std::lround(horizon * 1000.0));
  EXPECT_GE(qp["failures"].get<long>(), 0);
  EXPECT_LT(qp["failures"].get<long>(), qp["solves"].get<long>() / 100) << qp.dump();
  EXPECT_GT(qp["median_seconds"].get<double>(), 0.0);
  EXPECT_LE(qp["median_seconds"].get<double>(), qp["max_seconds"].get<double>());
  EXPECT_GE(summary["contact_mismatches"].get<long>(), 0);
  EXPECT_NE(run.out.find("QP " + std::to_string(qp["solves"].get<long>()) + " steps"), std::string::npos) << run.out;
}

TEST_F(Simulate, TheViewerCarriesTheSimulationBesideThePlan) {
  const fs::path simulated = simulatedBeside();
  const fs::path page = *folder_ / "simulated.html";
  // Found beside the solution without being named.
  const RunResult run = launchKleg({"view", solution().string(), "--out", page.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json plans = plansOf(page);
  ASSERT_EQ(plans.size(), 1u);
  ASSERT_TRUE(plans[0].contains("simulation")) << "the page holds no simulation";
  const json& shown = plans[0]["simulation"];
  const json plan = readJson(solution());
  const json summary = readJson(simulated / "simulate.json");
  EXPECT_EQ(shown["folder"], simulated.string());
  EXPECT_EQ(shown["controller"], "joint_pd");
  EXPECT_EQ(shown["completed"], summary["completed"]);
  EXPECT_EQ(shown["fell"], summary["fell"]);
  ASSERT_EQ(shown["frames"].size(), plan["legs"].size());
  for (std::size_t leg = 0; leg < plan["legs"].size(); ++leg)
    EXPECT_EQ(shown["frames"][leg], plan["robot"]["legs"][leg]["frame"]);

  // Every row of the plan's time (the settle's are left out), at its knots,
  // with the simulated base, joints, CoM and forces of simulate.csv to the
  // page's 6 significant digits.
  const CsvTable csv = readCsv(simulated / "simulate.csv");
  std::vector<const std::vector<double>*> rows;
  for (const auto& row : csv.rows)
    if (row[0] >= 0.0) rows.push_back(&row);
  ASSERT_EQ(shown["time"].size(), plan["time"].size());
  ASSERT_EQ(shown["time"].size(), rows.size());
  ASSERT_EQ(shown["rows"].get<std::size_t>(), rows.size());
  const auto near = [](double shown_value, double written) {
    return std::abs(shown_value - written) <= 1e-5 * std::max(1.0, std::abs(written));
  };
  const std::vector<std::string> joints = plan["joints"]["names"].get<std::vector<std::string>>();
  const std::vector<std::string> legs = plan["legs"].get<std::vector<std::string>>();
  const char* base_columns[] = {"base_x", "base_y", "base_z", "base_qx", "base_qy", "base_qz", "base_qw"};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<double>& row = *rows[r];
    ASSERT_TRUE(near(shown["time"][r].get<double>(), plan["time"][r].get<double>())) << r;
    for (int c = 0; c < 7; ++c)
      ASSERT_TRUE(near(shown["base"][r][c].get<double>(), row[csv.column(base_columns[c])])) << r << " " << c;
    for (int c = 0; c < 3; ++c)
      ASSERT_TRUE(near(shown["com"][r][c].get<double>(), row[csv.column(std::string("com_") + "xyz"[c])])) << r;
    for (std::size_t j = 0; j < joints.size(); ++j)
      ASSERT_TRUE(near(shown["q"][r][j].get<double>(), row[csv.column("q_" + joints[j])])) << r << " " << joints[j];
    for (std::size_t leg = 0; leg < legs.size(); ++leg)
      for (int c = 0; c < 3; ++c)
        ASSERT_TRUE(near(shown["force"][r][leg][c].get<double>(),
                         row[csv.column("force_" + legs[leg] + "_" + "xyz"[c])])) << r << " " << legs[leg];
  }
  // Physically the simulated robot's: over the plan, which starts and ends at
  // rest, the feet carry its weight on average, and it moves with the plan.
  double support = 0.0;
  for (const json& knot : shown["force"])
    for (const json& foot : knot) support += foot[2].get<double>() / static_cast<double>(rows.size());
  EXPECT_NEAR(support, plan["mass"].get<double>() * 9.81, 0.05 * plan["mass"].get<double>() * 9.81);
  const double travelled = shown["base"].back()[0].get<double>() - shown["base"][0][0].get<double>();
  const double planned = plan["joints"]["base"].back()[0].get<double>() - plan["joints"]["base"][0][0].get<double>();
  EXPECT_GT(travelled, 0.5 * planned);

  // Named, the same folder gives the same page.
  const fs::path named = *folder_ / "named.html";
  ASSERT_EQ(launchKleg({"view", solution().string(), "--simulation", simulated.string(), "--out", named.string()})
                .exit_status,
            0);
  EXPECT_EQ(plansOf(named), plans);
  // A solution with no simulation beside it shows the plan alone.
  const fs::path alone = edited("alone.json", [](json&) {});
  const fs::path plain = *folder_ / "alone.html";
  ASSERT_EQ(launchKleg({"view", alone.string(), "--out", plain.string()}).exit_status, 0);
  EXPECT_FALSE(plansOf(plain)[0].contains("simulation"));
}

TEST_F(Simulate, TheViewerRefusesAMissingOrMismatchedSimulation) {
  const fs::path simulated = simulatedBeside();
  const std::string folder = simulated.string();
  expectViewRefused({solution().string(), "--simulation", (*folder_ / "nowhere").string()}, {"nowhere", "no such folder"});
  // A plan other than the one simulated: its CoM moved, a joint renamed, no joints.
  const fs::path moved = edited("moved.json", [](json& s) {
    for (json& knot : s["com"]) knot[0] = knot[0].get<double>() + 0.05;
  });
  expectViewRefused({moved.string(), "--simulation", folder},
                    {"simulate.csv:", "planned_com_x", "is not the CoM of", "moved.json", "another plan"});
  const fs::path renamed = edited("renamed.json", [](json& s) { s["joints"]["names"][0] = "other_joint"; });
  expectViewRefused({renamed.string(), "--simulation", folder}, {"simulate.csv:1", "q_other_joint", "another robot"});
  const fs::path no_joints = edited("view_no_joints.json", [](json& s) { s.erase("joints"); });
  expectViewRefused({no_joints.string(), "--simulation", folder}, {"view_no_joints.json", "joints", "URDF"});
  // A folder without its summary, or with a table cut short.
  const fs::path partial = *folder_ / "partial";
  fs::create_directories(partial);
  fs::copy_file(simulated / "simulate.csv", partial / "simulate.csv", fs::copy_options::overwrite_existing);
  fs::remove(partial / "simulate.json");
  expectViewRefused({solution().string(), "--simulation", partial.string()}, {"simulate.json", "does not exist"});
  fs::copy_file(simulated / "simulate.json", partial / "simulate.json");
  std::string table = readText(simulated / "simulate.csv");
  table.resize(table.rfind(',', table.size() - 2));
  std::ofstream(partial / "simulate.csv", std::ios::trunc) << table << '\n';
  expectViewRefused({solution().string(), "--simulation", partial.string()}, {"simulate.csv:", "expected"});
}

TEST_F(Simulate, AnUnknownControllerIsRefused) {
  expectRefused({solution().string(), "--controller", "mpc"}, {"--controller", "mpc", "wbc or pd"});
}

TEST_F(Simulate, ASolutionWithoutJointsIsRefused) {
  const fs::path path = edited("no_joints.json", [](json& s) { s.erase("joints"); });
  expectRefused({path.string()}, {path.string(), "joints"});
}

TEST_F(Simulate, ASolutionWithoutForcesOrWithABadForceLimitIsRefused) {
  const fs::path path = edited("no_force.json", [](json& s) { s.erase("force"); });
  expectRefused({path.string()}, {path.string(), "force", "missing"});
  const fs::path limit = edited("bad_limit.json", [](json& s) { s["robot"]["legs"][1]["max_normal_force"] = -5.0; });
  expectRefused({limit.string()}, {limit.string(), "robot.legs[1].max_normal_force", "positive"});
}

TEST_F(Simulate, AMissingUrdfIsRefused) {
  const fs::path path = edited("missing_urdf.json", [this](json& s) { s["robot"]["urdf"] = (*folder_ / "gone.urdf").string(); });
  expectRefused({path.string()}, {path.string(), "robot.urdf", "gone.urdf", "does not exist"});
}

TEST_F(Simulate, AUrdfOtherThanThePlansIsRefused) {
  // The plan's URDF with one comment more: the same robot to MuJoCo, but not
  // the file the plan's masses and joints were derived from.
  const json planned = readJson(solution());
  const fs::path urdf = *folder_ / "go2_edited.urdf";
  std::ofstream(urdf) << readText(planned["robot"]["urdf"].get<std::string>()) << "<!-- edited -->\n";
  const fs::path path = edited("other_urdf.json", [&](json& s) { s["robot"]["urdf"] = urdf.string(); });
  expectRefused({path.string()}, {path.string(), "robot.sha256", "go2_edited.urdf", "not the URDF the plan was made for"});
  // Without the fingerprint it is not a solution kleg wrote.
  const fs::path bare = edited("no_sha.json", [](json& s) { s["robot"].erase("sha256"); });
  expectRefused({bare.string()}, {bare.string(), "robot.sha256"});
}

TEST_F(Simulate, AMissingPackageIsRefused) {
  const fs::path path = edited("missing_package.json", [](json& s) { s["robot"]["urdf"] = "package://no_such_robot/x.urdf"; });
  expectRefused({path.string()}, {path.string(), "robot.urdf", "no_such_robot"});
}

TEST_F(Simulate, AFootFrameTheUrdfLacksIsRefused) {
  const fs::path path = edited("no_frame.json", [](json& s) { s["robot"]["legs"][2]["frame"] = "no_such_foot"; });
  expectRefused({path.string()}, {path.string(), "robot.legs[2].frame", "no_such_foot"});
}

TEST_F(Simulate, ARateWhoseStepDoesNotDivideTheIntervalIsRefused) {
  expectRefused({solution().string(), "--rate", "333"}, {"--rate 333", "does not divide", "0.02 s"});
  // A step longer than the interval divides nothing.
  expectRefused({solution().string(), "--rate", "10"}, {"--rate 10", "does not divide"});
  expectRefused({solution().string(), "--rate", "0"}, {"--rate 0", "positive"});
  expectRefused({solution().string(), "--rate", "-1000"}, {"--rate -1000", "positive"});
}

TEST_F(Simulate, ANonPositiveFrictionIsRefused) {
  expectRefused({solution().string(), "--friction", "0"}, {"--friction 0", "positive"});
  expectRefused({solution().string(), "--friction", "-0.5"}, {"--friction -0.5", "positive"});
}

TEST_F(Simulate, ANonNumericOptionIsRefused) {
  expectRefused({solution().string(), "--rate", "fast"}, {"--rate", "fast"});
}

TEST_F(Simulate, ATerrainThatIsNotLevelPiecesIsRefused) {
  // A gap: the planner's ground stays level under it, a hole would not.
  const fs::path path = edited("gap.json", [](json& s) {
    s["terrain"]["type"] = "gap";
    s["terrain"].erase("levels");
  });
  expectRefused({path.string()}, {path.string(), "terrain.type", "gap", "level pieces"});
  const fs::path unordered = edited("unordered.json", [](json& s) {
    s["terrain"]["levels"] = {{"edges", {0.5, 0.4}}, {"heights", {0.0, 0.05, 0.1}}};
  });
  expectRefused({unordered.string()}, {unordered.string(), "terrain.levels.edges[1]", "increase"});
  const fs::path short_heights = edited("short_heights.json", [](json& s) {
    s["terrain"]["levels"] = {{"edges", {0.5}}, {"heights", {0.0}}};
  });
  expectRefused({short_heights.string()}, {short_heights.string(), "terrain.levels.heights", "2 numbers"});
}

/// An example planned into a folder of its own, removed after the test.
class SimulateExample : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kSimulateBuilt || !kRobotLayerBuilt) GTEST_SKIP() << "needs MuJoCo and Pinocchio";
    folder = freshFolder("kleg_simulate_example");
  }
  void TearDown() override {
    if (!folder.empty()) fs::remove_all(folder);
  }

  /// Plans `example` into folder/plan: its solution.json, read (null when the plan failed).
  json plan(const std::string& example) {
    solution = folder / "plan" / "solution.json";
    const RunResult run = launchKleg({"plan", (fs::path(KLEG_EXAMPLES_DIR) / example).string(), "--quiet",
                                      "--no-plots", "--out", (folder / "plan").string()});
    EXPECT_EQ(run.exit_status, 0) << run.output();
    return run.exit_status == 0 ? readJson(solution) : json();
  }

  fs::path folder, solution;
};

/// `kleg simulate SOLUTION ARGUMENTS --no-plots --out OUT`: its summary, the
/// exit status `expected`.
json simulated(const fs::path& solution, std::vector<std::string> arguments, const fs::path& out, int expected) {
  std::vector<std::string> all{"simulate", solution.string(), "--no-plots", "--out", out.string()};
  all.insert(all.end(), arguments.begin(), arguments.end());
  const RunResult run = launchKleg(all);
  EXPECT_EQ(run.exit_status, expected) << run.output();
  json summary = readJson(out / "simulate.json");
  summary["console"] = run.out;
  return summary;
}

TEST_F(SimulateExample, AnymalCClimbsThePlannedStairsWithoutFalling) {
  const json plan = this->plan("anymal_c_stairs.yaml");
  ASSERT_FALSE(plan.is_null());
  // The ground simulated is the planner's: three 5 cm steps from x = 0.5, 0.35 m deep.
  const json& levels = plan["terrain"]["levels"];
  ASSERT_EQ(levels["edges"].size(), 3u);
  EXPECT_NEAR(levels["edges"][2].get<double>(), 1.2, 1e-12);
  EXPECT_NEAR(levels["heights"][3].get<double>(), 0.15, 1e-12);

  const json summary = simulated(solution, {}, folder / "simulate", 0);
  EXPECT_FALSE(summary["fell"].get<bool>()) << summary["console"].get<std::string>();
  EXPECT_TRUE(summary["completed"].get<bool>());
  // MuJoCo's robot weighs what the plan's does: the settled feet carry m g.
  EXPECT_NEAR(summary["settle"]["support_ratio"].get<double>(), 1.0, 0.02);
  EXPECT_LT(summary["com_error_max"].get<double>(), 0.05);
  EXPECT_LT(summary["com_error_final"].get<double>(), 0.01);
  for (const json& stance : summary["stances"]) EXPECT_TRUE(stance["touched"].get<bool>()) << stance.dump();
  EXPECT_EQ(summary["qp"]["failures"].get<long>(), 0);

  // It ends on the landing, 0.15 m up, its feet carrying its weight there.
  const CsvTable csv = readCsv(folder / "simulate" / "simulate.csv");
  const std::vector<double>& first = csv.rows.front();
  const std::vector<double>& last = csv.rows.back();
  const int com_z = csv.column("com_z");
  const double climbed = last[com_z] - first[com_z];
  EXPECT_NEAR(climbed, 0.15, 0.01);
  EXPECT_GT(last[csv.column("com_x")], 1.2 + 0.3);
  double support = 0.0;
  for (const std::string& leg : plan["legs"].get<std::vector<std::string>>()) support += last[csv.column("force_" + leg + "_z")];
  EXPECT_NEAR(support, plan["mass"].get<double>() * 9.81, 0.05 * plan["mass"].get<double>() * 9.81);
}

/// The largest |F_t| / F_n of any planned contact force (normal force above 1 N).
double largestFrictionRatio(const json& plan) {
  double largest = 0.0;
  for (std::size_t i = 0; i < plan["force"].size(); ++i)
    for (std::size_t k = 0; k < plan["force"][i].size(); ++k) {
      const json& f = plan["force"][i][k];
      if (!plan["contact"][i][k].get<bool>() || f[2].get<double>() < 1.0) continue;
      largest = std::max(largest, std::hypot(f[0].get<double>(), f[1].get<double>()) / f[2].get<double>());
    }
  return largest;
}

TEST_F(SimulateExample, APlanForAGrippyFloorSlipsOnASmoothOneAndSaysSo) {
  const json plan = this->plan("go2_dash.yaml");
  ASSERT_FALSE(plan.is_null());
  ASSERT_EQ(plan["friction"].get<double>(), 1.0);
  // The plan asks for more friction than the smooth floor has.
  EXPECT_GT(largestFrictionRatio(plan), 0.3);

  const json grippy = simulated(solution, {"--friction", "1.0"}, folder / "grippy", 0);
  EXPECT_FALSE(grippy["fell"].get<bool>());
  EXPECT_FALSE(grippy["slipped"].get<bool>()) << grippy["console"].get<std::string>();
  EXPECT_EQ(grippy["slipped_stances"].get<long>(), 0);
  for (const json& stance : grippy["stances"]) EXPECT_LE(stance["slip"].get<double>(), 0.01) << stance.dump();
  EXPECT_NE(grippy["console"].get<std::string>().find("none beyond 0.01 m"), std::string::npos);

  const json smooth = simulated(solution, {"--friction", "0.3"}, folder / "smooth", 0);
  EXPECT_EQ(smooth["friction"].get<double>(), 0.3);
  // The controller keeps the plan's μ: the robot is not told the floor changed.
  EXPECT_NEAR(smooth["controller"]["friction_pyramid"].get<double>(), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(smooth["slipped"].get<bool>()) << smooth["console"].get<std::string>();
  EXPECT_EQ(smooth["slip_limit"].get<double>(), 0.01);
  long beyond = 0;
  for (const json& stance : smooth["stances"]) beyond += stance["slip"].get<double>() > 0.01;
  EXPECT_GT(beyond, 0);
  EXPECT_EQ(smooth["slipped_stances"].get<long>(), beyond);
  double slip = 0.0;
  for (const auto& [leg, value] : smooth["slip_max"].items()) slip = std::max(slip, value.get<double>());
  EXPECT_GT(slip, 0.01);
  EXPECT_NE(smooth["console"].get<std::string>().find("slipped, " + std::to_string(beyond) + " beyond 0.01 m"),
            std::string::npos)
      << smooth["console"].get<std::string>();
}

TEST(SimulateWithoutMuJoCo, SaysWhatItNeeds) {
  if (kSimulateBuilt) GTEST_SKIP() << "this build has MuJoCo (Simulate.*)";
  const fs::path folder = freshFolder("kleg_simulate_without");
  const fs::path file = folder / "solution.json";
  std::ofstream(file) << "{}";
  const RunResult run = launchKleg({"simulate", file.string(), "--out", (folder / "out").string()});
  EXPECT_EQ(run.exit_status, 2) << run.output();
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find("MuJoCo"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder / "out"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace kleg::test
