/// The kleg command line end to end: the files `plan` writes and their keys,
/// the exit codes, and the other subcommands.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kleg/solvers/solver_registry.h"
#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using CommandLine = SmallTrotFolder;

TEST_F(CommandLine, PlanWritesEverySolutionKeyWithTheRightShapes) {
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", scenario_, "--out", out.string(), "--no-plots"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.output().find("converged"), std::string::npos);
  for (const char* file : {"solution.json", "trajectory.csv", "summary.txt", "layout.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;

  const json s = readJson(out / "solution.json");
  for (const char* key : {"scenario", "solver", "status", "iterations", "solve_seconds", "setup_seconds", "objective",
                          "objective_terms", "max_violation", "dt", "mass", "gravity", "friction", "legs", "time",
                          "com", "lin_mom", "ang_mom", "contact", "force", "foot", "footholds", "external_force"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["scenario"], "small_trot");
  EXPECT_EQ(s["solver"], "kleg-ipm");  // the default
  EXPECT_EQ(s["status"], "converged");
  const int N = 20, K = 4;
  EXPECT_EQ(s["time"].size(), N + 1u);
  EXPECT_EQ(s["com"].size(), N + 1u);
  EXPECT_EQ(s["com"][0].size(), 3u);
  EXPECT_EQ(s["contact"].size(), static_cast<std::size_t>(N));
  EXPECT_EQ(s["contact"][0].size(), static_cast<std::size_t>(K));
  EXPECT_EQ(s["force"].size(), static_cast<std::size_t>(N));
  EXPECT_EQ(s["force"][0].size(), static_cast<std::size_t>(K));
  EXPECT_EQ(s["foot"][0][0].size(), 3u);
  EXPECT_EQ(s["external_force"].size(), static_cast<std::size_t>(N));
  EXPECT_EQ(s["legs"], json({"LF", "RF", "LH", "RH"}));
  EXPECT_EQ(s["gravity"], json({0.0, 0.0, -9.81}));
  double sum = 0.0;
  for (const char* term : {"lin_mom", "ang_mom", "force", "foothold"}) sum += s["objective_terms"][term].get<double>();
  EXPECT_NEAR(sum, s["objective"].get<double>(), 1e-9 * s["objective"].get<double>());
  for (const auto& f : s["footholds"]) {
    for (const char* key : {"leg", "first_interval", "last_interval", "position", "desired"})
      EXPECT_TRUE(f.contains(key)) << key;
    EXPECT_LE(f["first_interval"].get<int>(), f["last_interval"].get<int>());
  }
  // Off contact: zero force.
  for (int i = 0; i < N; ++i)
    for (int leg = 0; leg < K; ++leg)
      if (!s["contact"][i][leg].get<bool>()) {
        EXPECT_EQ(s["force"][i][leg], json({0.0, 0.0, 0.0}));
      }

  std::ifstream csv(out / "trajectory.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, N + 2);  // header and one row per knot
}

TEST_F(CommandLine, ANonConvergedSolveExitsOneAndMarksItsOutputs) {
  const fs::path out = folder_ / "out";
  const RunResult run = launchKleg({"plan", scenario_, "--out", out.string(), "--no-plots", "--set", "solver.max_iterations=2"});
  EXPECT_EQ(run.exit_status, 1) << run.output();
  EXPECT_NE(run.output().find("NOT CONVERGED"), std::string::npos);
  const json s = readJson(out / "solution.json");
  EXPECT_EQ(s["status"], "max_iterations");
  EXPECT_EQ(s["converged"], false);
}

TEST_F(CommandLine, OverridesReachTheProblem) {
  const RunResult run = launchKleg({"check", scenario_, "--set", "gait.dt=0.1"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.output().find("10 intervals"), std::string::npos) << run.output();
  const RunResult bad = launchKleg({"check", scenario_, "--set", "robot.mass=-1"});
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.output().find("--set robot.mass"), std::string::npos) << bad.output();
}

TEST_F(CommandLine, CheckInspectAndListDescribeTheProblem) {
  const RunResult check = launchKleg({"check", scenario_});
  ASSERT_EQ(check.exit_status, 0) << check.output();
  EXPECT_NE(check.output().find("variables"), std::string::npos);

  const RunResult inspect = launchKleg({"inspect", scenario_, "--out", (folder_ / "layout").string(), "--no-plots"});
  ASSERT_EQ(inspect.exit_status, 0) << inspect.output();
  for (const char* block : {"com", "lin_mom", "ang_mom", "foothold LF #0", "dynamics", "friction", "reachability",
                            "terrain contact", "initial state", "final state"})
    EXPECT_NE(inspect.output().find(block), std::string::npos) << block;
  const json layout = readJson(folder_ / "layout" / "layout.json");
  EXPECT_EQ(layout["jacobian"]["rows"].size(), layout["jacobian"]["cols"].size());

  const RunResult list = launchKleg({"list"});
  ASSERT_EQ(list.exit_status, 0);
  for (const char* name : {"stance", "support", "swing", "flight", "trot", "wave", "tripod", "flat", "heightmap", "ipopt"})
    EXPECT_NE(list.output().find(name), std::string::npos) << name;
}

TEST_F(CommandLine, CompareWritesOneRecordPerSolver) {
  const fs::path out = folder_ / "compare";
  const RunResult run =
      launchKleg({"compare", scenario_, "--solvers", "ipopt,ceres", "--out", out.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  const json records = readJson(out / "compare.json");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["solver"], "ipopt");
  EXPECT_EQ(records[1]["solver"], "ceres");
  for (const auto& r : records) {
    EXPECT_EQ(r["status"], "converged");
    EXPECT_LT(r["resimulation_error"].get<double>(), 1e-3);
  }
  EXPECT_NEAR(records[0]["objective"].get<double>(), records[1]["objective"].get<double>(),
              1e-4 * records[0]["objective"].get<double>());
  EXPECT_TRUE(fs::exists(out / "compare.csv"));
}

TEST_F(CommandLine, CompareAndTheSolverOptionOfferEverySolverTheRegistryHas) {
  const std::string still = (folder_ / "still.yaml").string();
  std::ofstream(still) << "name: still\n" << standingStill(0.2);
  const fs::path out = folder_ / "compare";
  const RunResult run = launchKleg({"compare", still, "--out", out.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  std::vector<std::string> compared;
  for (const auto& r : readJson(out / "compare.json")) compared.push_back(r["solver"].get<std::string>());
  EXPECT_EQ(compared, solverNames());

  const RunResult help = launchKleg({"plan", "--help"});
  ASSERT_EQ(help.exit_status, 0) << help.output();
  for (const std::string& name : solverNames()) EXPECT_NE(help.output().find(name), std::string::npos) << name;
}

TEST_F(CommandLine, PlanDrawsItsFiguresAndKeepsItsOutputsWithoutPython) {
  const fs::path out = folder_ / "plots";
  const RunResult run = launchKleg({"plan", scenario_, "--quiet", "--out", out.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  for (const char* figure : {"com.png", "momentum.png", "forces.png", "feet.png", "top_view.png", "side_view.png",
                             "plan.gif", "layout.png"})
    EXPECT_GT(fs::exists(out / figure) ? fs::file_size(out / figure) : 0u, 1000u) << figure;

  const fs::path bare = folder_ / "no_python";
  const RunResult without = launchKleg({"plan", scenario_, "--quiet", "--out", bare.string()},
                                        {-1, {"KLEG_PYTHON=/nonexistent/python3"}});
  EXPECT_EQ(without.exit_status, 0) << without.output();
  EXPECT_NE(without.output().find("plots skipped"), std::string::npos) << without.output();
  EXPECT_TRUE(fs::exists(bare / "solution.json"));
  EXPECT_FALSE(fs::exists(bare / "com.png"));
}

TEST_F(CommandLine, PlotsDrawsTheNamedFiguresAndShowsTheirTimes) {
  const fs::path out = folder_ / "some";
  const RunResult run = launchKleg({"plan", scenario_, "--out", out.string(), "--plots", "com,forces"});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_TRUE(fs::exists(out / "com.png"));
  EXPECT_TRUE(fs::exists(out / "forces.png"));
  for (const char* figure : {"momentum.png", "feet.png", "top_view.png", "side_view.png", "plan.gif", "layout.png"})
    EXPECT_FALSE(fs::exists(out / figure)) << figure;
  // A line per figure with its seconds, and the total.
  EXPECT_NE(run.out.find("drew com.png"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("drew forces.png"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("figures: 2 drawn in "), std::string::npos) << run.out;

  // plan.html is a figure of --plots, drawn and counted with the others or alone.
  const RunResult with_page = launchKleg({"plan", scenario_, "--out", out.string(), "--plots", "com,view"});
  ASSERT_EQ(with_page.exit_status, 0) << with_page.output();
  EXPECT_NE(with_page.out.find("drew plan.html"), std::string::npos) << with_page.out;
  EXPECT_NE(with_page.out.find("figures: 2 drawn in "), std::string::npos) << with_page.out;
  EXPECT_TRUE(fs::exists(out / "plan.html"));
  const RunResult page_alone = launchKleg({"plan", scenario_, "--out", out.string(), "--plots", "view"});
  ASSERT_EQ(page_alone.exit_status, 0) << page_alone.output();
  EXPECT_NE(page_alone.out.find("figures: 1 drawn in "), std::string::npos) << page_alone.out;
  EXPECT_FALSE(fs::exists(out / "com.png"));

  const RunResult quiet = launchKleg({"plan", scenario_, "--quiet", "--out", out.string(), "--plots", "com"});
  ASSERT_EQ(quiet.exit_status, 0) << quiet.output();
  EXPECT_EQ(quiet.out.find("drew com.png"), std::string::npos) << quiet.out;
  EXPECT_EQ(quiet.out.find("figures:"), std::string::npos) << quiet.out;
  EXPECT_TRUE(fs::exists(out / "com.png"));
}

TEST_F(CommandLine, AnUnknownFigureIsRefusedWithTheNames) {
  const fs::path never = folder_ / "never";
  const RunResult run = launchKleg({"plan", scenario_, "--out", never.string(), "--plots", "com,nosuch"});
  EXPECT_EQ(run.exit_status, 2) << run.output();
  EXPECT_NE(run.err.find("nosuch"), std::string::npos) << run.err;
  for (const char* name : {"com", "momentum", "forces", "feet", "top_view", "side_view", "orientation", "joints", "plan", "layout"})
    EXPECT_NE(run.err.find(name), std::string::npos) << name << " is not listed in: " << run.err;
  EXPECT_FALSE(fs::exists(never));
  EXPECT_EQ(launchKleg({"plan", scenario_, "--out", never.string(), "--plots", "com", "--no-plots"}).exit_status, 2);
}

TEST_F(CommandLine, PlotDrawsWhatPlanDrawsLayoutIncluded) {
  const fs::path out = folder_ / "numbers";
  ASSERT_EQ(launchKleg({"plan", scenario_, "--quiet", "--no-plots", "--out", out.string()}).exit_status, 0);
  const fs::path figures = folder_ / "figures";
  const RunResult run = launchKleg({"plot", (out / "solution.json").string(), "--out", figures.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  for (const char* figure : {"com.png", "momentum.png", "forces.png", "feet.png", "top_view.png", "side_view.png",
                             "plan.gif", "layout.png", "plan.html"})
    EXPECT_TRUE(fs::exists(figures / figure)) << figure;
  EXPECT_NE(run.out.find("figures: 9 drawn in "), std::string::npos) << run.out;  // plan.html counted
}

TEST_F(CommandLine, UsageErrorsExitTwo) {
  EXPECT_EQ(launchKleg({}).exit_status, 2);
  EXPECT_EQ(launchKleg({"plan"}).exit_status, 2);
  EXPECT_EQ(launchKleg({"frobnicate"}).exit_status, 2);
  const RunResult solver = launchKleg({"plan", scenario_, "--solver", "nosuch", "--no-plots", "--out", (folder_ / "never").string()});
  EXPECT_EQ(solver.exit_status, 2);
  EXPECT_NE(solver.output().find("unknown solver 'nosuch'"), std::string::npos) << solver.output();
  EXPECT_FALSE(fs::exists(folder_ / "never"));
}

}  // namespace
}  // namespace kleg::test
