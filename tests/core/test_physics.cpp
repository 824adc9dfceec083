/// Physical checks of solved plans: the weight is carried, the torque has the
/// right sign, the solved forces re-simulate to the solved states, legs off
/// the ground carry nothing and feet in contact stay put.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "kleg/core/blocks/centroidal_dynamics_constraint.h"
#include "kleg/core/output/plan.h"
#include "kleg/solvers/solver.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

TEST(Physics, StandingStillCarriesTheWeightEquallyWithZeroMomenta) {
  const PlanningProblem pp = problemFrom(standingStill());
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Plan plan = extractPlan(pp, result.x);
  const double weight_share = pp.scenario->robot.mass * 9.81 / 4.0;
  for (const auto& forces : plan.force) {
    for (const Eigen::Vector3d& F : forces) {
      EXPECT_NEAR(F.z(), weight_share, 1e-4 * weight_share);
      EXPECT_NEAR(F.head<2>().norm(), 0.0, 1e-6);
    }
  }
  for (std::size_t i = 0; i < plan.time.size(); ++i) {
    EXPECT_LT(plan.lin_mom[i].norm(), 1e-7);
    EXPECT_LT(plan.ang_mom[i].norm(), 1e-7);
    EXPECT_LT((plan.com[i] - pp.scenario->startCom()).norm(), 1e-7);
  }
  // Only the force term remains: ½ w_F Σ ‖F‖².
  EXPECT_NEAR(plan.objective_terms.at("lin_mom"), 0.0, 1e-10);
  EXPECT_NEAR(plan.objective_terms.at("foothold"), 0.0, 1e-8);
}

TEST(Physics, AFootAheadOfTheComPushingUpPitchesTheBodyNoseUp) {
  // One leg ahead of the CoM (+x) pushing up (+z): the moment (S − c) × F is along −y.
  const std::string yaml =
      "robot:\n  mass: 10\n  nominal_height: 0.4\n  legs:\n    - {name: front, nominal: [0.3, 0, -0.4], range: [0.1, 0.1, 0.1]}\n"
      "task: {start: [0, 0], goal: [0, 0]}\n"
      "gait:\n  dt: 0.1\n  phases:\n    - {type: stance, duration: 0.1}\n";
  const PlanningProblem pp = problemFrom(yaml);
  const Layout& L = pp.layout;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(pp.problem.variableCount());
  x.segment<3>(L.comIndex(0)) << 0.0, 0.0, 0.4;
  x.segment<3>(L.footholdIndex(0, 0)) << 0.3, 0.0, 0.0;
  x.segment<3>(L.forceIndex(0, 0)) << 0.0, 0.0, 100.0;
  const auto& blocks = pp.problem.constraintBlocks();
  const auto dynamics = std::find_if(blocks.begin(), blocks.end(), [](const auto& b) { return b->name() == "dynamics"; });
  ASSERT_NE(dynamics, blocks.end());
  Eigen::VectorXd g((*dynamics)->rows());
  (*dynamics)->values(x.data(), g.data());
  // With k_0 = k_1 = 0 the row is −Δt τ, so τ = −g/Δt.
  const Eigen::Vector3d torque = -g.segment<3>(6) / L.dt;
  EXPECT_NEAR(torque.y(), -0.3 * 100.0, 1e-9);
  EXPECT_NEAR(torque.x(), 0.0, 1e-12);
  EXPECT_NEAR(torque.z(), 0.0, 1e-12);
}

class SolvedGait : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new PlanningProblem(problemFrom(smallTrot(0.05)));
    result_ = new SolverResult(solveQuietly(*problem_));
    plan_ = new Plan(extractPlan(*problem_, result_->x));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete result_;
    delete problem_;
  }
  static PlanningProblem* problem_;
  static SolverResult* result_;
  static Plan* plan_;
};
PlanningProblem* SolvedGait::problem_ = nullptr;
SolverResult* SolvedGait::result_ = nullptr;
Plan* SolvedGait::plan_ = nullptr;

TEST_F(SolvedGait, Converges) {
  EXPECT_TRUE(result_->converged()) << result_->brief();
  EXPECT_LE(result_->max_violation, 1e-6);
}

TEST_F(SolvedGait, ReSimulatingTheSolvedForcesReproducesTheStates) {
  EXPECT_LT(resimulationError(*problem_, *plan_), 1e-6);
  // The goal is reached at rest.
  EXPECT_NEAR(plan_->com.back().x(), 0.3, 1e-6);
  EXPECT_LT(plan_->lin_mom.back().norm(), 1e-6);
}

TEST_F(SolvedGait, LegsOffTheGroundHaveNoForceVariableAndCarryNothing) {
  const Layout& L = problem_->layout;
  int swing_intervals = 0;
  for (int i = 0; i < L.interval_count; ++i) {
    for (int leg = 0; leg < L.leg_count; ++leg) {
      if (L.schedule->inContact(i, leg)) {
        EXPECT_GE(L.forceIndex(i, leg), 0);
        continue;
      }
      ++swing_intervals;
      EXPECT_EQ(L.forceIndex(i, leg), -1);
      EXPECT_EQ(plan_->force[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)], Eigen::Vector3d::Zero());
    }
  }
  EXPECT_EQ(swing_intervals, 2 * 6 * 2);  // two legs off for 6 intervals, twice
}

TEST_F(SolvedGait, FeetNeverMoveDuringAContactRunAndRunsSpanPhases) {
  // LF is down in stance, support [0, 3] and again from the last stance on: two runs.
  int lf_runs = 0;
  for (const PlannedFoothold& f : plan_->footholds) {
    if (f.leg == 0) ++lf_runs;
    for (int i = f.first_interval; i <= f.last_interval; ++i)
      EXPECT_EQ(plan_->foot[static_cast<std::size_t>(i)][static_cast<std::size_t>(f.leg)], f.position);
  }
  EXPECT_EQ(lf_runs, 2);
  EXPECT_EQ(problem_->layout.schedule->runs().front().last, 9);  // stance (4) + support (6) intervals
}

TEST_F(SolvedGait, ForcesStayInsideTheFrictionPyramidAndFeetOnTheGround) {
  const double mu = problem_->scenario->environment.friction;
  for (std::size_t i = 0; i < plan_->force.size(); ++i)
    for (const Eigen::Vector3d& F : plan_->force[i]) {
      EXPECT_LE(std::abs(F.x()), mu * F.z() + 1e-6);
      EXPECT_LE(std::abs(F.y()), mu * F.z() + 1e-6);
    }
  for (const PlannedFoothold& f : plan_->footholds) EXPECT_NEAR(f.position.z(), 0.0, 1e-8);
}

TEST_F(SolvedGait, TheObjectiveTermsSumToTheObjective) {
  double sum = 0.0;
  for (const auto& [term, value] : plan_->objective_terms) sum += value;
  EXPECT_NEAR(sum, result_->objective, 1e-9 * result_->objective);
}

}  // namespace
}  // namespace kleg::test

namespace kleg::test {
namespace {

/// A stance that shifts the body 0.2 m: the front feet would like more than
/// f_max, so the limit is active and must hold (a bound on flat ground, a row
/// in the surface frame on a slope), to the tolerance in newtons whatever
/// the size of f_max.
void expectNormalForceLimitHolds(const std::string& terrain, double mass = 30.0) {
  const double limit = 0.27 * mass * 9.81;
  const std::string yaml = quadrupedRobot(mass, "  max_normal_force: " + std::to_string(limit) + "\n") +
                           "environment: {terrain: " + terrain + "}\n" +
                           (terrain == "{type: flat}" ? "" : "planner: {enabled: true}\n") +  // a slope needs the pass
                           "task: {start: [0, 0], goal: [0.2, 0.0]}\n"
                           "gait:\n  dt: 0.05\n  phases:\n    - {type: stance, duration: 1.0}\n";
  const PlanningProblem pp = problemFrom(yaml);
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Plan plan = extractPlan(pp, result.x);
  double largest = 0.0;
  for (std::size_t i = 0; i < plan.force.size(); ++i)
    for (std::size_t leg = 0; leg < plan.force[i].size(); ++leg) {
      const Eigen::Vector3d& S = plan.foot[i][leg];
      const Eigen::Vector3d n = pp.scenario->environment.terrain->frame(S.x(), S.y()).R.col(2);
      largest = std::max(largest, n.dot(plan.force[i][leg]));
    }
  EXPECT_LE(largest, limit + 1e-6);
  EXPECT_GT(largest, limit - 1e-3);  // active somewhere
}

TEST(Physics, TheNormalForceLimitHoldsOnFlatGround) { expectNormalForceLimitHolds("{type: flat}"); }
TEST(Physics, TheNormalForceLimitHoldsOnASlope) {
  expectNormalForceLimitHolds("{type: slope, x: -1.0, grade: 0.1}");
}
TEST(Physics, ALargeNormalForceLimitHoldsToTheToleranceInNewtons) {
  // f_max ≈ 800 N: a relative slack of 1e-8 on the bound would already be 8e-6 N.
  expectNormalForceLimitHolds("{type: slope, x: -1.0, grade: 0.1}", 300.0);
  expectNormalForceLimitHolds("{type: flat}", 300.0);
}

}  // namespace
}  // namespace kleg::test
