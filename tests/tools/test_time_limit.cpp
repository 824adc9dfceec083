/// `solver.time_limit` is honoured by every solver: a tiny limit on a problem
/// that takes far longer ends with status time_limit, exit status 1, outputs
/// written, and the run comes back within about one iteration. The limit is
/// the whole run's: the terrain pass and the figures stop at it too.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "kleg/solvers/solver_registry.h"
#include "support/json_file.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

const std::string kTrot = (fs::path(KLEG_EXAMPLES_DIR) / "quadruped_trot.yaml").string();
constexpr double kTinyLimit = 1e-3;  ///< [s]
/// [s] a limited solve may overrun its limit by its setup and one iteration:
/// for the 480-interval trot, well under a second here, a few with sanitizers.
constexpr double kPromptSolve = 5.0;
constexpr double kPromptRun = 30.0;  ///< [s] the whole `kleg plan`, setup and outputs included

/// The trot at dt 0.005 (480 intervals) for the sparse solvers; the dense
/// SLSQP refuses that size, so it gets the trot at dt 0.05 (48 intervals),
/// still far more than a millisecond of work.
std::string dtFor(const std::string& solver) { return solver == "nlopt-slsqp" ? "0.05" : "0.005"; }

nlohmann::json solutionIn(const fs::path& out) {
  return readJson(out / "solution.json");
}

class TimeLimit : public testing::TestWithParam<std::string> {};

TEST_P(TimeLimit, TinyLimitStopsWithStatusTimeLimit) {
  const std::string solver = GetParam();
  const fs::path out = freshFolder("kleg_time_limit");
  const RunResult run = launchKleg({"plan", kTrot, "--solver", solver, "--out", out.string(), "--no-plots", "--quiet",
                                 "--set", "gait.dt=" + dtFor(solver), "--set",
                                 "solver.time_limit=" + std::to_string(kTinyLimit)});
  EXPECT_TRUE(run.exited) << run.how() << "\n" << run.err;
  EXPECT_EQ(run.exit_status, 1) << run.out << run.err;
  EXPECT_LT(run.seconds, kPromptRun) << "the run did not return promptly";
  ASSERT_TRUE(fs::exists(out / "solution.json")) << run.out << run.err;
  const nlohmann::json solution = solutionIn(out);
  EXPECT_EQ(solution.at("status").get<std::string>(), "time_limit") << solution.at("message");
  EXPECT_FALSE(solution.at("converged").get<bool>());
  EXPECT_LT(solution.at("solve_seconds").get<double>(), kPromptSolve);
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(EverySolver, TimeLimit, testing::ValuesIn(solverNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

/// The same limit written in the scenario file rather than on the command line.
TEST(TimeLimitKey, ScenarioKeyIsHonoured) {
  const fs::path folder = freshFolder("kleg_time_limit_key");
  std::string text = readText(kTrot);
  const std::string solver_line = "solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}";
  const auto at = text.find(solver_line);
  ASSERT_NE(at, std::string::npos) << "the trot example changed its solver line";
  text.replace(at, solver_line.size(), "solver: {name: kleg-ipm, max_iterations: 500, time_limit: 1.0e-3}");
  const auto dt = text.find("dt: 0.02");
  ASSERT_NE(dt, std::string::npos);
  text.replace(dt, 8, "dt: 0.005");
  std::ofstream(folder / "trot.yaml") << text;

  const RunResult run = launchKleg({"plan", (folder / "trot.yaml").string(), "--out", (folder / "out").string(),
                                 "--no-plots", "--quiet"});
  EXPECT_EQ(run.exit_status, 1) << run.how() << run.out << run.err;
  EXPECT_EQ(solutionIn(folder / "out").at("status").get<std::string>(), "time_limit");
  fs::remove_all(folder);
}

/// [s] a run limited to kRunLimit may overrun it by its last check and the
/// outputs, far less than the 30 s the phase would take unstopped.
constexpr double kRunLimit = 2.0;
constexpr double kOverrun = 5.0;

/// A wall across the walk: the terrain pass searches for the whole of its
/// planner.time_limit (30 s) and finds no path; the run's limit stops it.
TEST(TimeLimitRun, StopsTheTerrainPass) {
  const fs::path out = freshFolder("kleg_time_limit");
  const RunResult run = launchKleg({"plan", kTrot, "--out", out.string(), "--no-plots",
                                    "--quiet", "--set", "task.goal=[2.0, 0.0]", "--set",
                                    "planner={enabled: true, planner: RRTConnect, time_limit: 30}", "--set",
                                    "environment.no_go=[{polygon: [[0.9, -3.0], [1.0, -3.0], [1.0, 3.0], [0.9, 3.0]]}]",
                                    "--set", "solver.time_limit=" + std::to_string(kRunLimit)});
  EXPECT_LT(run.seconds, kRunLimit + kOverrun) << run.err;
  EXPECT_EQ(run.exit_status, 2) << run.how() << run.out << run.err;
  ASSERT_EQ(lines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("solver.time_limit: the run's time limit of 2 s ran out in the terrain pass"),
            std::string::npos)
      << run.err;
  fs::remove_all(out);
}

/// A plotting interpreter that would take a minute is killed at the limit;
/// the numeric outputs stay, the half-drawn figure does not.
TEST(TimeLimitRun, StopsTheFigures) {
  const fs::path out = freshFolder("kleg_time_limit");
  const fs::path python = fakePython(freshFolder("kleg_fake_python"), "exec sleep 60");
  const RunResult run = launchKleg({"plan", kTrot, "--out", out.string(), "--quiet", "--set", "gait.dt=0.05", "--set",
                                    "solver.time_limit=" + std::to_string(kRunLimit)},
                                   {-1, {"KLEG_PYTHON=" + python.string()}});
  EXPECT_LT(run.seconds, kRunLimit + kOverrun) << run.err;
  EXPECT_EQ(run.exit_status, 0) << run.how() << run.out << run.err;
  EXPECT_NE(run.err.find("kleg: plots stopped: the time limit of 2 s was reached"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(out / "solution.json"));
  EXPECT_FALSE(fs::exists(out / "com.png"));
  fs::remove_all(python.parent_path());
  fs::remove_all(out);
}

}  // namespace
}  // namespace kleg::test
