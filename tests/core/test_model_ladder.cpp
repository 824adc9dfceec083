/// The model ladder (docs/model.md): the point-mass relaxation is never above
/// the centroidal optimum, a rigid-body plan re-simulates through eqs (5)–(8),
/// a very heavy body behaves like the centroidal model, and a warm start
/// from the relaxation reaches the same optimum.

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "kleg/core/output/plan.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/core/model/euler_rate_map.h"
#include "kleg/core/model/euler_rotation.h"
#include "kleg/phases/gait_builder.h"
#include "support/plugin_path.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"
#include "support/example_scenarios.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

/// The small trot as a rigid body of the given principal inertia [kg m²].
std::string rigidTrot(const std::string& inertia) {
  return "model: rigid_body\n" + quadrupedRobot(30.0, "  inertia: " + inertia + "\n") +
         "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\n"
         "gait:\n" + smallTrotGait();
}

std::shared_ptr<const Scenario> withModel(const std::string& yaml, Model model) {
  auto scenario = std::make_shared<Scenario>(*scenarioFrom(yaml));
  scenario->model = model;
  return scenario;
}

TEST(ModelLadder, PointMassHasNoAngularMomentumAndSixDynamicsRowsPerInterval) {
  const PlanningProblem centroidal = assemble(withModel(smallTrot(), Model::centroidal));
  const PlanningProblem point_mass = assemble(withModel(smallTrot(), Model::point_mass));
  EXPECT_FALSE(point_mass.layout.hasAngularMomentum());
  const int N = centroidal.layout.interval_count;
  const int knots = N + 1;
  EXPECT_EQ(point_mass.problem.variableCount(), centroidal.problem.variableCount() - 3 * knots);
  // Rows (7) on every interval and the six k boundary rows are gone.
  EXPECT_EQ(point_mass.problem.constraintCount(), centroidal.problem.constraintCount() - 3 * N - 6);
  for (const auto& cost : point_mass.problem.costBlocks()) EXPECT_NE(cost.term, CostTerm::kAngularMomentum);
}

TEST(ModelLadder, PointMassReportsTheAngularMomentumItsForcesImply) {
  const PlanningProblem pp = assemble(withModel(smallTrot(), Model::point_mass));
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Plan plan = extractPlan(pp, result.x);
  ASSERT_EQ(plan.ang_mom.size(), plan.time.size());
  EXPECT_EQ(plan.ang_mom.front(), Vector3d::Zero());
  // The trot pairs push on diagonal feet off the CoM: the relaxation, which
  // does not care, leaves some angular momentum behind.
  double largest = 0.0;
  for (const Vector3d& k : plan.ang_mom) largest = std::max(largest, k.norm());
  EXPECT_GT(largest, 1e-3);
  EXPECT_LT(resimulationError(pp, plan), 1e-6);
}

TEST(ModelLadder, ARigidBodyPlanReSimulatesThroughEquationsFiveToEight) {
  const PlanningProblem pp = problemFrom(rigidTrot("[0.3, 0.8, 0.9]"));
  ASSERT_TRUE(pp.layout.hasOrientation());
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Plan plan = extractPlan(pp, result.x);
  ASSERT_EQ(plan.orientation.size(), plan.time.size());
  EXPECT_LT(resimulationError(pp, plan), 1e-6);

  // Eq (8) by hand at every interval, and θ_0 level at the start heading.
  const Eigen::Matrix3d inverse_inertia = pp.scenario->robot.inertia->inverse();
  EXPECT_LT(plan.orientation.front().norm(), 1e-9);
  double worst = 0.0;
  bool turned = false;
  for (std::size_t i = 0; i + 1 < plan.time.size(); ++i) {
    const Vector3d& theta = plan.orientation[i];
    const Eigen::Matrix3d R = EulerRotation(theta).matrix();
    const Vector3d omega = R * inverse_inertia * R.transpose() * plan.ang_mom[i];
    const Vector3d defect = EulerRateMap(theta).matrix() * (plan.orientation[i + 1] - theta) - pp.layout.dt * omega;
    worst = std::max(worst, defect.cwiseAbs().maxCoeff());
    turned = turned || (plan.orientation[i + 1] - theta).norm() > 1e-6;
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_TRUE(turned) << "the trot's angular momentum should rock the body a little";
  // A wrongly integrated orientation is caught.
  Plan tampered = plan;
  tampered.orientation[3].x() += 1e-3;
  EXPECT_GT(resimulationError(pp, tampered), 5e-4);
}

TEST(ModelLadder, AVeryHeavyBodyDoesNotTurnAndMeetsTheCentroidalOptimum) {
  // With I_b = 1e6 the body barely rotates: θ stays on θ_d and the box is the
  // heading box, so the optimum is the centroidal one.
  const PlanningProblem rigid = problemFrom(rigidTrot("[1.0e6, 1.0e6, 1.0e6]"));
  const PlanningProblem centroidal = assemble(withModel(rigidTrot("[1.0e6, 1.0e6, 1.0e6]"), Model::centroidal));
  const SolverResult rigid_result = solveQuietly(rigid);
  const SolverResult centroidal_result = solveQuietly(centroidal);
  ASSERT_TRUE(rigid_result.converged()) << rigid_result.brief();
  ASSERT_TRUE(centroidal_result.converged()) << centroidal_result.brief();
  EXPECT_NEAR(rigid_result.objective, centroidal_result.objective, 1e-6 * centroidal_result.objective);
  const Plan plan = extractPlan(rigid, rigid_result.x);
  for (const Vector3d& theta : plan.orientation) EXPECT_LT(theta.norm(), 1e-5);
}

TEST(ModelLadder, AWarmStartFromThePointMassReachesTheSameOptimum) {
  const auto scenario = scenarioFrom(rigidTrot("[0.3, 0.8, 0.9]"));
  std::vector<PlanningProblem> both = assembleModels(scenario, {Model::point_mass, Model::rigid_body});
  const SolverResult relaxed = solveQuietly(both[0]);
  ASSERT_TRUE(relaxed.converged()) << relaxed.brief();
  const SolverResult cold = solveQuietly(both[1]);
  const Eigen::VectorXd guess = warmStartGuess(both[0], relaxed.x, both[1]);
  // c, l, F, S are the relaxation's; θ is the reference's; k is eq (7) integrated.
  const Layout& L = both[1].layout;
  EXPECT_EQ(guess.segment<3>(L.comIndex(7)), relaxed.x.segment<3>(both[0].layout.comIndex(7)));
  EXPECT_EQ(guess.segment<3>(L.orientationIndex(7)), both[1].problem.initialGuess().segment<3>(L.orientationIndex(7)));
  EXPECT_EQ(guess.segment<3>(L.angMomIndex(7)), integratedAngularMomentum(both[0], relaxed.x)[7]);
  both[1].problem.setInitialGuess(guess);
  const SolverResult warm = solveQuietly(both[1]);
  ASSERT_TRUE(cold.converged()) << cold.brief();
  ASSERT_TRUE(warm.converged()) << warm.brief();
  EXPECT_NEAR(warm.objective, cold.objective, 1e-6 * cold.objective);
}

TEST(ModelLadder, ARigidQuadrupedTurnsOnTheSpotToTheGoalHeadingAndEndsAtRest) {
  const std::string yaml = "model: rigid_body\n" + quadrupedRobot(30.0, "  inertia: [0.5, 1.3, 1.6]\n") +
                           "task: {start: [0.0, 0.0], goal: [0.0, 0.0], start_yaw: 0.0, yaw: 1.5707963267948966}\n"
                           "gait:\n"
                           "  dt: 0.04\n"
                           "  pattern: {type: trot, cycles: 4, swing: 0.2, stance: 0.0, settle: 0.2}\n";
  const PlanningProblem pp = problemFrom(yaml);
  const SolverResult result = solveQuietly(pp);
  ASSERT_TRUE(result.converged()) << result.brief();
  const Plan plan = extractPlan(pp, result.x);
  EXPECT_NEAR(plan.orientation.front().z(), 0.0, 1e-9);
  EXPECT_NEAR(plan.orientation.back().z(), M_PI / 2.0, 1e-8);
  EXPECT_LT(plan.ang_mom.back().norm(), 1e-8);
  EXPECT_LT(plan.lin_mom.back().norm(), 1e-8);
  EXPECT_LT((plan.com.back() - plan.com.front()).head<2>().norm(), 1e-8);
  // Half way through, the body is turning left: positive yaw momentum, and
  // the feet gave it (the torque about z is what eq (7) integrates).
  const std::size_t middle = plan.time.size() / 2;
  EXPECT_GT(plan.ang_mom[middle].z(), 0.05);
  EXPECT_GT(plan.orientation[middle].z(), 0.5);
  EXPECT_LT(plan.orientation[middle].z(), 1.1);
  EXPECT_LT(resimulationError(pp, plan), 1e-6);
}

TEST(ModelLadder, ThePointMassOptimumIsNeverAboveTheCentroidalOneOnAnyExample) {
  loadPhasePlugin(pluginPath("kleg_jump_phase"), SourceLocation{"--plugin", 0});
  const std::vector<fs::path> examples = loadableExamples();
  ASSERT_GE(examples.size(), 16u);
  for (const fs::path& path : examples) {
    const auto scenario =
        std::make_shared<Scenario>(loadScenarioFile(path.string(), {"solver.verbose=false", kUnhurriedPlanner}));
    const Model model = scenario->model == Model::point_mass ? Model::centroidal : scenario->model;
    std::vector<PlanningProblem> both = assembleModels(scenario, {Model::point_mass, model});
    const SolverResult relaxed = solveQuietly(both[0]);
    const SolverResult full = solveQuietly(both[1]);
    ASSERT_TRUE(relaxed.converged()) << path.filename() << ": " << relaxed.brief();
    ASSERT_TRUE(full.converged()) << path.filename() << ": " << full.brief();
    EXPECT_LE(relaxed.objective, full.objective * (1.0 + 1e-8)) << path.filename();
  }
}

}  // namespace
}  // namespace kleg::test
