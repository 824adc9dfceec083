/// kleg-ipm on optimized swings: P_λ,j is a state of knot j, and the
/// smoothness cost's second differences join knots j − 1..j + 1, so the
/// factorization stays a chain of one front per knot whose widest front is
/// that of drawn swings plus a constant, at every step: the work grows
/// linearly with the horizon. Every example converges with `robot.swing:
/// optimized` (one test each, so that they run in parallel); on the two
/// stairs, which need feasibility restoration, every swing foot is in its
/// box and clear of the treads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "kleg/phases/gait_builder.h"
#include "kleg/solvers/ipm/front_kernels.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/stage_analysis.h"
#include "kleg/solvers/ipm/staged_kkt.h"
#include "solvers/jump_plugin.h"
#include "support/robot_layer.h"
#include "support/solver_fixtures.h"
#include "support/swing_checks.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

const std::string kTrot = std::string(KLEG_SOURCE_DIR) + "/examples/quadruped_trot.yaml";

struct Fronts {
  int count;
  int widest;
};

Fronts frontsOf(const std::string& dt, const std::string& swing) {
  const PlanningProblem pp =
      assemble(std::make_shared<Scenario>(loadScenarioFile(kTrot, {"gait.dt=" + dt, "robot.swing=" + swing})));
  const StagedKkt kkt(pp.problem, std::vector<char>(static_cast<std::size_t>(pp.problem.variableCount()), 0));
  EXPECT_EQ(kkt.frontCount(), pp.layout.knot_count) << swing << " at dt " << dt;
  return {kkt.frontCount(), kkt.widestFront()};
}

TEST(IpmSwings, OptimizedSwingsWidenTheFrontsByTheSameConstantAtEveryStep) {
  // Measured on this trot: 42 drawn, 60 optimized at every step (docs/model.md).
  constexpr int kWider = 18;
  std::vector<int> extra;
  for (const char* dt : {"0.02", "0.01", "0.005", "0.0025"}) {
    const Fronts drawn = frontsOf(dt, "drawn"), optimized = frontsOf(dt, "optimized");
    EXPECT_EQ(optimized.count, drawn.count);
    EXPECT_GT(optimized.widest, drawn.widest) << "dt " << dt;
    EXPECT_LE(optimized.widest, drawn.widest + kWider) << "dt " << dt;
    extra.push_back(optimized.widest - drawn.widest);
    std::printf("dt %-7s %5d fronts, widest %4d drawn, %4d optimized\n", dt, drawn.count, drawn.widest,
                optimized.widest);
  }
  for (int e : extra) EXPECT_EQ(e, extra.front()) << "the fronts widen by more on a finer grid";
}

TEST(IpmSwings, EveryFrontOfTheOptimizedTrotButTheLastTwoHasItsWidthsAtCompileTime) {
  // docs/solvers.md, "The front kernels": at Δt = 0.02, 40 of the 121 fronts
  // begin or end a swing; only the last two (33 + 9, 9 + 0) take the
  // run-time loops.
  const PlanningProblem pp =
      assemble(std::make_shared<Scenario>(loadScenarioFile(kTrot, {"gait.dt=0.02", "robot.swing=optimized"})));
  const FrontLayout layout =
      analyseStages(pp.problem, std::vector<char>(static_cast<std::size_t>(pp.problem.variableCount()), 0));
  const auto run_time = front_kernels::kernelsOf<0, 0>(front_kernels::fastestInstructionSet()).factor;
  const std::vector<std::pair<int, int>> swing_end_widths{{15, 21}, {15, 27}, {27, 21}, {27, 33}};
  int at_run_time = 0, swing_ends = 0;
  for (const FrontVariables& f : layout.fronts) {
    at_run_time += front_kernels::kernelsFor(f.pivots, f.handed).factor == run_time;
    swing_ends += std::count(swing_end_widths.begin(), swing_end_widths.end(), std::pair{f.pivots, f.handed});
  }
  ASSERT_EQ(layout.fronts.size(), 121u);
  EXPECT_EQ(at_run_time, 2);
  EXPECT_EQ(front_kernels::kernelsFor(layout.fronts[119].pivots, layout.fronts[119].handed).factor, run_time);
  EXPECT_EQ(front_kernels::kernelsFor(layout.fronts[120].pivots, layout.fronts[120].handed).factor, run_time);
  EXPECT_EQ(swing_ends, 40);
}

/// The trot at `dt` with `swing`, solved by kleg-ipm with at most
/// `correctors` centrality correctors per step.
SolverResult trotWithCorrectors(const std::string& dt, const std::string& swing, int correctors) {
  const PlanningProblem pp = assemble(std::make_shared<Scenario>(loadScenarioFile(
      kTrot, {"gait.dt=" + dt, "robot.swing=" + swing,
              "solver.ipm.max_centrality_correctors=" + std::to_string(correctors)})));
  return solveQuietly(pp, "kleg-ipm");
}

TEST(IpmSwings, CentralityCorrectorsSaveIterationsOnTheFinestGridAndLeaveTheDrawnTrot) {
  // At Δt = 0.0025 a few box rows at each swing's apex cut the optimized
  // solve's steps (docs/solvers.md, "Optimized swing feet"); the drawn
  // trot takes every step whole, so the correctors change none of it.
  const SolverResult plain = trotWithCorrectors("0.0025", "optimized", 0);
  const SolverResult corrected = trotWithCorrectors("0.0025", "optimized", IpmOptions{}.max_centrality_correctors);
  ASSERT_TRUE(plain.converged()) << plain.brief();
  ASSERT_TRUE(corrected.converged()) << corrected.brief();
  EXPECT_LT(corrected.iterations, plain.iterations);
  EXPECT_NEAR(corrected.objective, plain.objective, 1e-6 * plain.objective);
  const SolverResult drawn = trotWithCorrectors("0.0025", "drawn", 0);
  const SolverResult drawn_corrected = trotWithCorrectors("0.0025", "drawn", 3);
  EXPECT_EQ(drawn_corrected.iterations, drawn.iterations);
  EXPECT_EQ(drawn_corrected.objective, drawn.objective);
  EXPECT_TRUE(drawn_corrected.x == drawn.x) << "the drawn trot moved";
}

/// The examples this build loads, sorted by name.
std::vector<std::string> loadableExamples() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(KLEG_EXAMPLES_DIR))
    if (entry.path().extension() == ".yaml" && loadableHere(entry.path()))
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> examplesWithOptimizedSwings() { return loadableExamples(); }

class OptimizedSwingsOnExample : public ::testing::TestWithParam<std::string> {};

TEST_P(OptimizedSwingsOnExample, KlegIpmConverges) {
  loadPhasePlugin(jumpPlugin(), SourceLocation{"--plugin", 0});
  const std::string file = std::string(KLEG_EXAMPLES_DIR) + "/" + GetParam();
  const PlanningProblem pp =
      assemble(std::make_shared<Scenario>(loadScenarioFile(file, {"robot.swing=optimized"})));
  ASSERT_GT(pp.layout.air_runs.size(), 0u) << "no swing to optimize";
  const SolverResult result = solveQuietly(pp, "kleg-ipm");
  EXPECT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  EXPECT_LE(result.max_violation, quietOptions(pp).tolerance);
}

TEST(IpmSwings, EveryExampleIsTested) {
  // A new example joins the tests above by itself.
  EXPECT_GE(examplesWithOptimizedSwings().size(), 25u);
}

TEST(IpmSwings, OnBothStairsEverySwingFootIsInItsBoxAndClearsTheTreads) {
  // Both stairs pass through feasibility restoration on the way
  // (docs/solvers.md, "Optimized swing feet").
  for (const char* example : {"stairs.yaml", "anymal_c_stairs.yaml"}) {
    SCOPED_TRACE(example);
    const std::string file = std::string(KLEG_EXAMPLES_DIR) + "/" + example;
    if (!loadableHere(file)) continue;  // ANYmal C is read from its URDF
    const PlanningProblem pp =
        assemble(std::make_shared<Scenario>(loadScenarioFile(file, {"robot.swing=optimized"})));
    const SolverResult result = solveQuietly(pp, "kleg-ipm");
    ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
    EXPECT_GT(expectSwingsInBoxesAndClear(pp, result.x), 100);
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, OptimizedSwingsOnExample, ::testing::ValuesIn(examplesWithOptimizedSwings()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param.substr(0, info.param.find('.'));
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace kleg::test
