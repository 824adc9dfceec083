/// robot.swing: optimized: which knots of an air run hold a variable P (free
/// ends, one-interval runs, flights), the stage of each P, the swing box's
/// rows (the lift-off knot checked, the touch-down knot left to the stance
/// block), the clearance window, the smoothness cost and the first guess; and
/// that a drawn swing leaves the problem as it was.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "kleg/core/blocks/foot_box_constraint.h"
#include "kleg/core/model/air_run.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/stairs_terrain.h"
#include "kleg/core/terrain_pass/swing_guess.h"
#include "support/robot_layer.h"
#include "support/solver_fixtures.h"
#include "support/highest_ground.h"
#include "support/small_swing_gait.h"
#include "support/swing_checks.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

PlanningProblem problemWith(const std::string& swing) { return problemFrom(smallSwingGait(swing)); }

const ConstraintBlock* blockNamed(const Problem& problem, const std::string& name) {
  for (const auto& block : problem.constraintBlocks())
    if (block->name() == name) return block.get();
  return nullptr;
}

TEST(OptimizedSwings, AirRunsHaveTheirEndsAndMarginsAsTheScheduleSays) {
  const PlanningProblem pp = problemWith("optimized");
  const Layout& L = pp.layout;
  ASSERT_EQ(L.interval_count, 12);
  std::vector<std::tuple<int, int, int, bool, bool>> runs;  // leg, a, b, lift, touch
  for (const AirRun& r : L.air_runs) runs.emplace_back(r.leg, r.first, r.last, r.lift >= 0, r.touch >= 0);
  const std::vector<std::tuple<int, int, int, bool, bool>> expected{
      {0, 7, 7, true, true}, {1, 2, 5, true, true}, {1, 9, 11, true, false},
      {2, 2, 5, true, true}, {3, 0, 1, false, true}};
  EXPECT_EQ(runs, expected);
  // max(1, ⌈0.1 n⌉).
  for (const auto& [n, margin] : std::vector<std::pair<int, int>>{{1, 1}, {5, 1}, {10, 1}, {11, 2}, {20, 2}, {21, 3}})
    EXPECT_EQ((AirRun{0, 0, n - 1, 0, 0}.clearanceMargin()), margin) << "n = " << n;
}

TEST(OptimizedSwings, PIsAVariableInsideEachRunAndAtItsFreeEnds) {
  const PlanningProblem pp = problemWith("optimized");
  const Layout& L = pp.layout;
  std::set<std::pair<int, int>> with;  // (knot, leg)
  for (int j = 0; j < L.knot_count; ++j)
    for (int leg = 0; leg < L.leg_count; ++leg)
      if (L.swingIndex(j, leg) >= 0) with.insert({j, leg});
  const std::set<std::pair<int, int>> expected{
      {3, 1}, {4, 1}, {5, 1},              // a+1..b between two footholds
      {3, 2}, {4, 2}, {5, 2},              //
      {10, 1}, {11, 1}, {12, 1},           // a+1..b and the free last end N
      {0, 3}, {1, 3}};                     // the free first end 0 and a+1..b
  EXPECT_EQ(with, expected);  // leg 0's one-interval run has none
  const PlanningProblem drawn = problemWith("");
  EXPECT_TRUE(drawn.layout.swing.empty());
  EXPECT_EQ(pp.problem.variableCount(), drawn.problem.variableCount() + 3 * static_cast<int>(expected.size()));
  // P of knot j belongs to stage j alone.
  const StageMap& stages = pp.problem.stages();
  for (const auto& [j, leg] : expected)
    for (int a = 0; a < 3; ++a) {
      const StageSpan span = stages.spans[static_cast<std::size_t>(L.swingIndex(j, leg) + a)];
      EXPECT_EQ(span.first, j);
      EXPECT_EQ(span.last, j);
    }
}

TEST(OptimizedSwings, TheSwingBoxChecksTheLiftOffKnotAndLeavesTouchDownToTheStanceBox) {
  const PlanningProblem pp = problemWith("optimized");
  const Layout& L = pp.layout;
  const ConstraintBlock* box = blockNamed(pp.problem, "swing reachability");
  ASSERT_NE(box, nullptr);
  std::set<std::pair<int, int>> checked;  // (knot, leg)
  for (int r = 0; r < box->rows(); r += 3) {
    const RowMeaning m = box->describeRow(r);
    EXPECT_EQ(m.interval, -1);
    checked.insert({m.knot, m.leg});
  }
  // The variables, and each lift-off knot a with S_lift (leg 0's one-interval run too).
  std::set<std::pair<int, int>> expected{{2, 1}, {2, 2}, {9, 1}, {7, 0}};
  for (int j = 0; j < L.knot_count; ++j)
    for (int leg = 0; leg < L.leg_count; ++leg)
      if (L.swingIndex(j, leg) >= 0) expected.insert({j, leg});
  EXPECT_EQ(checked, expected);
  EXPECT_EQ(box->rows(), 3 * static_cast<int>(expected.size()));
  // No knot is checked twice for one leg: the stance box has intervals of contact only.
  for (const auto& [j, leg] : checked)
    if (j < L.interval_count) {
      EXPECT_FALSE(L.schedule->inContact(j, leg)) << "knot " << j << " leg " << leg;
    }
}

TEST(OptimizedSwings, ClearanceRowsHoldTheClearanceInsideTheWindowAndTheGroundElsewhere) {
  const PlanningProblem pp = problemWith("optimized");
  const Layout& L = pp.layout;
  const ConstraintBlock* rows = blockNamed(pp.problem, "swing clearance");
  ASSERT_NE(rows, nullptr);
  ASSERT_EQ(rows->rows(), 11);
  int window = 0;
  for (int r = 0; r < rows->rows(); ++r) {
    const RowMeaning m = rows->describeRow(r);
    ASSERT_GE(L.swingIndex(m.knot, m.leg), 0);
    const AirRun* run = nullptr;
    for (const AirRun& a : L.air_runs)
      if (a.leg == m.leg && a.first <= m.knot && m.knot <= a.last + 1) run = &a;
    ASSERT_NE(run, nullptr);
    const bool inside = std::min(m.knot - run->first, run->last + 1 - m.knot) >= 1;
    EXPECT_DOUBLE_EQ(rows->lower()[r], inside ? 0.03 : 0.0) << "knot " << m.knot << " leg " << m.leg;
    EXPECT_EQ(rows->upper()[r], kInfinity);
    window += inside;
  }
  EXPECT_EQ(window, 9);  // all but the free ends: knot 0 of RH and knot 12 of RF
}

TEST(OptimizedSwings, TheSmoothnessCostIsZeroOnAStraightLineAtRestAndPenalisesABend) {
  const PlanningProblem pp = problemWith("optimized");
  const Layout& L = pp.layout;
  const QuadraticCost* smooth = nullptr;
  for (const QuadraticCost& c : pp.problem.costBlocks())
    if (c.term == CostTerm::kSwing) smooth = &c;
  ASSERT_NE(smooth, nullptr);
  EXPECT_DOUBLE_EQ(smooth->weight, 2.0 * pp.scenario->weights.swing);
  // 3 residuals per knot a..b+1 of every run with all its positions: 5 + 5 + 4 + 3 + 2 knots.
  EXPECT_EQ(smooth->residualCount(), 3 * (5 + 5 + 4 + 3 + 2));
  // Every foot and P of the run of RF on 2..5 at one point: no acceleration, no cost.
  Eigen::VectorXd x = pp.problem.initialGuess();
  const AirRun& run = L.air_runs[1];
  const Eigen::Vector3d still(0.3, -0.2, 0.0);
  for (int j = run.first; j <= run.last + 1; ++j) x.segment<3>(L.airFootIndex(run, j)) = still;
  // This run's 15 residuals (knots 2..6) come after those of leg 0's one-interval run.
  const auto runResidual = [&](const Eigen::VectorXd& at, int first_residual, int count) {
    double sum = 0.0;
    for (int r = first_residual; r < first_residual + count; ++r) {
      double value = 0.0;
      for (const auto& c : smooth->coefficients)
        if (c.row == r) value += c.value * at[c.col];
      sum += value * value;
    }
    return sum;
  };
  const int first = 3 * 2;  // after leg 0's one-interval run, knots 7 and 8
  EXPECT_NEAR(runResidual(x, first, 15), 0.0, 1e-18);
  // Lifting P_4 by h gives second differences h, −2h, h at knots 3, 4, 5 over Δt².
  const double h = 0.01, dt = L.dt;
  x[L.swingIndex(4, 1) + 2] += h;
  EXPECT_NEAR(runResidual(x, first, 15), 6.0 * h * h / std::pow(dt, 4), 1e-9 / std::pow(dt, 4));
}

TEST(OptimizedSwings, TheGuessCarriesTheMultipliersOfTheSwingRowsItHolds) {
  const PlanningProblem pp = problemWith("optimized");
  const Problem& problem = pp.problem;
  const Eigen::VectorXd& x = problem.initialGuess();
  const Eigen::VectorXd& y = problem.initialMultipliers();
  ASSERT_EQ(y.size(), problem.constraintCount());
  Eigen::VectorXd gradient(problem.variableCount()), g(problem.constraintCount());
  ASSERT_TRUE(problem.objectiveGradient(x.data(), gradient.data()).ok());
  ASSERT_TRUE(problem.constraints(x.data(), g.data()).ok());
  const SparsityPattern& pattern = problem.jacobianPattern();
  std::vector<double> jacobian(static_cast<std::size_t>(pattern.nonZeros()));
  ASSERT_TRUE(problem.jacobianValues(x.data(), jacobian.data()).ok());

  // Only the swing rows carry one, and only where the guess holds the row
  // at its bound (the margin inside) on the side the multiplier's sign says.
  std::vector<char> swing_row(static_cast<std::size_t>(problem.constraintCount()), 0);
  for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b) {
    const std::string& name = problem.constraintBlocks()[b]->name();
    if (name != "swing clearance" && name != "swing reachability") continue;
    for (int r = 0; r < problem.constraintBlocks()[b]->rows(); ++r)
      swing_row[static_cast<std::size_t>(problem.constraintOffset(b) + r)] = 1;
  }
  int held = 0;
  for (int r = 0; r < problem.constraintCount(); ++r) {
    if (std::abs(y[r]) < 1e-9) continue;
    EXPECT_TRUE(swing_row[static_cast<std::size_t>(r)]) << "row " << r;
    const double gap = y[r] < 0.0 ? g[r] - problem.constraintLower()[r] : problem.constraintUpper()[r] - g[r];
    EXPECT_NEAR(gap, kSwingGuessMargin, 1e-9) << "row " << r << ", y " << y[r];
    ++held;
  }
  EXPECT_GT(held, 0);
  // Along each P^z the cost's gradient and the rows' multipliers balance.
  Eigen::VectorXd balance = gradient;
  for (int e = 0; e < pattern.nonZeros(); ++e)
    balance[pattern.cols[e]] += jacobian[static_cast<std::size_t>(e)] * y[pattern.rows[e]];
  for (const int p : pp.layout.swing) {
    if (p >= 0) {
      EXPECT_NEAR(balance[p + 2], 0.0, 1e-9 * (1.0 + std::abs(gradient[p + 2]))) << "P^z at " << p;
    }
  }

  // None without optimized swings, and none once the guess is replaced.
  const PlanningProblem drawn = problemWith("drawn");
  EXPECT_EQ(drawn.problem.initialMultipliers().size(), drawn.problem.constraintCount());
  EXPECT_EQ(drawn.problem.initialMultipliers().cwiseAbs().maxCoeff(), 0.0);
  PlanningProblem moved = problemWith("optimized");
  moved.problem.setInitialGuess(moved.problem.initialGuess());
  EXPECT_EQ(moved.problem.initialMultipliers().cwiseAbs().maxCoeff(), 0.0);
}

TEST(OptimizedSwings, DrawnSwingsLeaveTheProblemAsItWas) {
  const PlanningProblem drawn = problemWith(""), explicit_drawn = problemWith("drawn");
  EXPECT_EQ(drawn.problem.variableCount(), explicit_drawn.problem.variableCount());
  EXPECT_EQ(drawn.problem.constraintCount(), explicit_drawn.problem.constraintCount());
  EXPECT_EQ(blockNamed(drawn.problem, "swing reachability"), nullptr);
  EXPECT_EQ(blockNamed(drawn.problem, "swing clearance"), nullptr);
  for (const QuadraticCost& c : drawn.problem.costBlocks()) EXPECT_NE(c.term, CostTerm::kSwing);
}

TEST(OptimizedSwings, OnTheStairsEverySwingKnotIsInItsBoxAndClearsTheTreads) {
  // The lift-off knot's box is new, and the knot before a touch-down on the
  // next tread holds the foot 3 cm above it in the same box: with the
  // footholds the drawn plan has, RF lands on the third tread at 1.6 s while
  // RH lifts off the ground, 0.24 m apart with the clearance in a box 0.20 m
  // tall. The terrain pass moves RF's foothold to the second tread instead.
  const std::string file = std::string(KLEG_SOURCE_DIR) + "/examples/stairs.yaml";
  const PlanningProblem pp =
      assemble(std::make_shared<Scenario>(loadScenarioFile(file, {"robot.swing=optimized", "solver.name=ipopt"})));
  ASSERT_TRUE(pp.layout.schedule->inContact(40, 1));
  EXPECT_NEAR(pp.problem.initialGuess()[pp.layout.footholdIndex(40, 1) + 2], 0.14, 1e-9);
  const PlanningProblem drawn = assemble(std::make_shared<Scenario>(loadScenarioFile(file)));
  EXPECT_NEAR(drawn.problem.initialGuess()[drawn.layout.footholdIndex(40, 1) + 2], 0.21, 1e-9);
  const SolverResult result = solveQuietly(pp, pp.scenario->solver.name);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Layout& L = pp.layout;
  const Eigen::VectorXd& x = result.x;
  const int knots = expectSwingsInBoxesAndClear(pp, x);
  EXPECT_EQ(knots, 8 * 2 * 2 * 4);  // 8 cycles × 2 supports × 2 legs up × 4 knots inside 5 intervals
  // The outputs (the CSV's, the figures' and the viewer's feet) are these P, not a drawn arc.
  const Plan plan = extractPlan(pp, x);
  for (int i = 0; i < L.interval_count; ++i)
    for (int leg = 0; leg < L.leg_count; ++leg)
      if (L.swingIndex(i, leg) >= 0) {
        EXPECT_EQ(plan.foot[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)], x.segment<3>(L.swingIndex(i, leg)))
            << "leg " << leg << " knot " << i;
      }
}

/// How far the rows of `block` are outside their bounds at x (0 when all hold).
double worstMiss(const ConstraintBlock& block, const Eigen::VectorXd& x) {
  Eigen::VectorXd g(block.rows());
  block.values(x.data(), g.data());
  double worst = 0.0;
  for (int r = 0; r < block.rows(); ++r) worst = std::max({worst, block.lower()[r] - g[r], g[r] - block.upper()[r]});
  return worst;
}

TEST(OptimizedSwings, OnBothStairsTheGuessClearsEveryStairEdgeByTheClearance) {
  // The guessed P lie the clearance above the highest tread within the
  // foot's radius wherever the window holds them, and rise higher than
  // that where h̄ reaches over an edge. Against the clearance rows they may
  // fall short by the difference between the guess's h̄ and the rows' (the
  // same disc over a wider region, so a shifted grid: 2.1 mm at most on
  // these stairs).
  for (const char* example : {"stairs.yaml", "anymal_c_stairs.yaml"}) {
    SCOPED_TRACE(example);
    const std::string file = std::string(KLEG_SOURCE_DIR) + "/examples/" + example;
    if (!loadableHere(file)) continue;  // ANYmal C is read from its URDF
    const PlanningProblem pp = assemble(std::make_shared<Scenario>(loadScenarioFile(file, {"robot.swing=optimized"})));
    const ConstraintBlock* clearance = blockNamed(pp.problem, "swing clearance");
    ASSERT_NE(clearance, nullptr);
    const Eigen::VectorXd x = pp.problem.initialGuess();
    EXPECT_LE(worstMiss(*clearance, x), 2.5e-3);
    const Layout& L = pp.layout;
    const Scenario& sc = *pp.scenario;
    const Terrain& terrain = *sc.environment.terrain;
    int over_edges = 0;
    for (const AirRun& run : L.air_runs)
      for (int j = run.first; j <= run.last + 1; ++j) {
        if (L.swingIndex(j, run.leg) < 0 || !run.inClearanceWindow(j)) continue;
        const Eigen::Vector3d p = x.segment<3>(L.swingIndex(j, run.leg));
        const double radius =
            sc.derived_robot ? sc.derived_robot->legs[static_cast<std::size_t>(run.leg)].foot_radius : 0.0;
        const double above = p.z() - highestWithin(terrain, p.x(), p.y(), radius);
        EXPECT_GE(above, sc.robot.swing_clearance - 1e-9) << "leg " << run.leg << " knot " << j;
        over_edges += above > sc.robot.swing_clearance + 0.01 ? 1 : 0;
      }
    EXPECT_GT(over_edges, 0) << "no guessed knot is raised over a stair edge";
  }
}

}  // namespace
}  // namespace kleg::test
