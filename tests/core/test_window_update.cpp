/// A receding window moved to another start of the same shape
/// (core/problem/window_update.h) is the problem assemble() makes for that
/// start: the same bounds, guess, objective and rows everywhere.

#include <gtest/gtest.h>

#include <random>

#include "kleg/core/problem/problem_builder.h"
#include "kleg/core/problem/window_update.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

/// A trot of identical support phases, so that windows a cycle apart share
/// a shape; `robot` and `extra` add keys to the robot and the scenario.
std::string trot(const std::string& model, const std::string& robot = "", const std::string& extra = "") {
  return "model: " + model + "\n" + quadrupedRobot(30.0, "  inertia: [0.5, 1.3, 1.6]\n" + robot) +
         "task: {start: [0.0, 0.0], goal: [0.6, 0.0]}\n"
         "gait:\n" + threeCycleTrotGait() + extra;
}

/// The window of `plan` from interval `first`, 15 intervals long, from a
/// moving state with a stance foot of leg 0.
std::shared_ptr<const Scenario> window(const Scenario& plan, int first, double push) {
  auto w = std::make_shared<Scenario>(plan);
  w->task.start_time = first * plan.gait.dt;
  w->task.end_time = (first + 15) * plan.gait.dt;
  w->task.start_state.com = Eigen::Vector3d(0.01 * first, push, 0.46);
  w->task.start_state.lin_mom = Eigen::Vector3d(9.0, 3.0 * push, -0.2);
  w->task.start_state.ang_mom = Eigen::Vector3d(0.1, -0.2, push);
  if (plan.model == Model::rigid_body) w->task.start_state.orientation = Eigen::Vector3d(0.02, -0.01, push);
  w->task.stance_feet = {{0, Eigen::Vector3d(0.35 + 0.01 * first, 0.2 + push, 0.0)}};
  return w;
}

void expectSameProblem(const Problem& updated, const Problem& fresh) {
  ASSERT_EQ(updated.variableCount(), fresh.variableCount());
  ASSERT_EQ(updated.constraintCount(), fresh.constraintCount());
  EXPECT_EQ(updated.initialGuess(), fresh.initialGuess());
  EXPECT_EQ(updated.constraintLower(), fresh.constraintLower());
  EXPECT_EQ(updated.constraintUpper(), fresh.constraintUpper());
  EXPECT_EQ(updated.variableLower(), fresh.variableLower());
  // The guess's multipliers (optimized swings) come with the guess.
  ASSERT_EQ(updated.initialMultipliers().size(), fresh.initialMultipliers().size());
  for (Eigen::Index r = 0; r < fresh.initialMultipliers().size(); ++r)
    EXPECT_NEAR(updated.initialMultipliers()[r], fresh.initialMultipliers()[r],
                1e-12 * std::max(1.0, std::abs(fresh.initialMultipliers()[r])))
        << "row " << r;
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x = fresh.initialGuess();
    for (Eigen::Index j = 0; j < x.size(); ++j) x[j] += noise(random);
    double f_updated = 0.0, f_fresh = 0.0;
    ASSERT_TRUE(updated.objective(x.data(), &f_updated).ok());
    ASSERT_TRUE(fresh.objective(x.data(), &f_fresh).ok());
    EXPECT_NEAR(f_updated, f_fresh, 1e-12 * std::max(1.0, std::abs(f_fresh)));
    Eigen::VectorXd g_updated(fresh.constraintCount()), g_fresh(fresh.constraintCount());
    Eigen::VectorXd d_updated(fresh.variableCount()), d_fresh(fresh.variableCount());
    ASSERT_TRUE(updated.constraints(x.data(), g_updated.data()).ok());
    ASSERT_TRUE(fresh.constraints(x.data(), g_fresh.data()).ok());
    EXPECT_EQ(g_updated, g_fresh);
    ASSERT_TRUE(updated.objectiveGradient(x.data(), d_updated.data()).ok());
    ASSERT_TRUE(fresh.objectiveGradient(x.data(), d_fresh.data()).ok());
    EXPECT_LT((d_updated - d_fresh).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

class WindowUpdate : public ::testing::TestWithParam<std::string> {};

TEST_P(WindowUpdate, MovedToAnotherStartItIsTheProblemAssembledThere) {
  const auto plan = scenarioFrom(trot(GetParam()));
  // Intervals 12 and 32 lie a trot cycle (20 intervals) apart.
  const auto early = window(*plan, 12, 0.0), late = window(*plan, 32, 0.03);
  ASSERT_EQ(windowShape(*early), windowShape(*late));
  PlanningProblem moved = assemble(early);
  updateWindow(moved, late);
  const PlanningProblem fresh = assemble(late);
  expectSameProblem(moved.problem, fresh.problem);
  EXPECT_EQ(moved.reference.com, fresh.reference.com);
  EXPECT_EQ(moved.reference.footholds, fresh.reference.footholds);
}

INSTANTIATE_TEST_SUITE_P(Models, WindowUpdate, ::testing::Values("point_mass", "centroidal", "rigid_body"));

TEST(WindowUpdate, WithOptimizedSwingsItIsTheProblemAssembledThereSwingGuessesIncluded) {
  const auto plan = scenarioFrom(trot("centroidal", "  swing: optimized\n"));
  const auto early = window(*plan, 12, 0.0), late = window(*plan, 32, 0.03);
  ASSERT_EQ(windowShape(*early), windowShape(*late));  // on flat ground h̄ is h wherever the window is
  PlanningProblem moved = assemble(early);
  ASSERT_FALSE(moved.layout.air_runs.empty());
  updateWindow(moved, late);
  const PlanningProblem fresh = assemble(late);
  expectSameProblem(moved.problem, fresh.problem);
  EXPECT_GT(fresh.problem.initialMultipliers().cwiseAbs().maxCoeff(), 0.0);
}

TEST(WindowShape, OffFlatGroundWindowsWithOptimizedSwingsAreEachTheirOwn) {
  // Each air run's swing terrain h̄ is built around the window's footholds.
  // (The pass is on, as a step needs it; windowShape reads the straight-line reference.)
  const std::string steps = "environment:\n  terrain: {type: step, x: 0.3, height: 0.05}\nplanner: {enabled: true}\n";
  const auto optimized = scenarioFrom(trot("centroidal", "  swing: optimized\n", steps));
  EXPECT_NE(windowShape(*window(*optimized, 12, 0.0)), windowShape(*window(*optimized, 32, 0.0)));
  const auto drawn = scenarioFrom(trot("centroidal", "", steps));
  EXPECT_EQ(windowShape(*window(*drawn, 12, 0.0)), windowShape(*window(*drawn, 32, 0.0)));
}

TEST(WindowShape, WindowsOfOtherPhasesOrStanceFeetDiffer) {
  const auto plan = scenarioFrom(trot("centroidal"));
  const std::string shape = windowShape(*window(*plan, 12, 0.0));
  EXPECT_NE(shape, windowShape(*window(*plan, 22, 0.0)));  // the other pair of legs down
  EXPECT_NE(shape, windowShape(*window(*plan, 13, 0.0)));  // the phases at other intervals
  auto no_feet = std::make_shared<Scenario>(*window(*plan, 12, 0.0));
  no_feet->task.stance_feet.clear();
  EXPECT_NE(shape, windowShape(*no_feet));
  PlanningProblem problem = assemble(window(*plan, 12, 0.0));
  EXPECT_THROW(updateWindow(problem, window(*plan, 22, 0.0)), std::logic_error);
}

}  // namespace
}  // namespace kleg::test
