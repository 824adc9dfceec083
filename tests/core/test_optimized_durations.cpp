/// Optimized phase durations (docs/model.md): each phase keeps its knots, its
/// interval length h_p = d_p / n_p is free within its bounds, Σ d_p = T.
/// With the bounds at the written durations the optimum is the fixed one; a
/// trot whose swing is too short for its step lengthens it; every model and
/// every solver plans with them; the plan re-simulates with the optimized steps.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "kleg/core/output/plan.h"
#include "kleg/core/output/warm_start.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr double kTolerance = 1e-6;  ///< solver.tolerance of the test scenarios

/// A trot of two cycles whose 0.15 s swings must carry the body 1 m between
/// two 0.5 s settles: far too short for the step.
std::string hurriedTrot(const std::string& timing, const std::string& robot_extra = "",
                        const std::string& model = "") {
  return model + quadrupedRobot(30.0, robot_extra) +
         "task: {start: [0.0, 0.0], goal: [1.0, 0.0]}\n"
         "gait:\n"
         "  dt: 0.05\n"
         "  pattern: {type: trot, cycles: 2, swing: 0.15, stance: 0.0, settle: 0.5}\n" +
         timing;
}

const std::string kOptimized = "  optimize_durations: {}\n";

SolverResult solved(const PlanningProblem& pp, const std::string& solver = "ipopt") {
  const SolverResult result = solveQuietly(pp, solver);
  EXPECT_TRUE(result.converged()) << solver << ": " << result.brief();
  return result;
}

/// Eqs (5)–(6) integrated with the grid's Δt instead of the solved steps:
/// the largest difference to the solved c and l.
double resimulationWithWrittenSteps(const PlanningProblem& pp, const Plan& plan) {
  const double m = pp.scenario->robot.mass;
  Eigen::Vector3d c = plan.com.front(), l = plan.lin_mom.front();
  double worst = 0.0;
  for (std::size_t i = 0; i < plan.force.size(); ++i) {
    Eigen::Vector3d force = m * pp.scenario->environment.gravityVector() + plan.external_force[i];
    for (const Eigen::Vector3d& F : plan.force[i]) force += F;
    c += pp.layout.dt / m * l;
    l += pp.layout.dt * force;
    worst = std::max({worst, (c - plan.com[i + 1]).cwiseAbs().maxCoeff(), (l - plan.lin_mom[i + 1]).cwiseAbs().maxCoeff()});
  }
  return worst;
}

TEST(OptimizedDurations, OffByDefaultNothingOfThemIsAssembled) {
  const PlanningProblem pp = problemFrom(smallTrot());
  EXPECT_FALSE(pp.layout.hasDurations());
  for (const VariableBlock& block : pp.problem.variableBlocks()) EXPECT_NE(block.name, "durations");
  for (const auto& block : pp.problem.constraintBlocks()) EXPECT_NE(block->name(), "horizon");
}

TEST(OptimizedDurations, OneVariablePerPhaseWithDefaultBoundsAndOneSumRow) {
  const PlanningProblem fixed = problemFrom(hurriedTrot(""));
  const PlanningProblem pp = problemFrom(hurriedTrot(kOptimized));
  const int phases = static_cast<int>(pp.scenario->gait.phases.size());
  ASSERT_TRUE(pp.layout.hasDurations());
  EXPECT_EQ(pp.problem.variableCount(), fixed.problem.variableCount() + phases);
  EXPECT_EQ(pp.problem.constraintCount(), fixed.problem.constraintCount() + 1);
  for (int p = 0; p < phases; ++p) {
    const int j = pp.layout.duration + p;
    const double written = pp.scenario->gait.phases[static_cast<std::size_t>(p)]->duration();
    EXPECT_DOUBLE_EQ(pp.problem.initialGuess()[j], written);  // the solve starts from the written durations
    EXPECT_DOUBLE_EQ(pp.problem.variableLower()[j], written / 2.0);
    EXPECT_DOUBLE_EQ(pp.problem.variableUpper()[j], 2.0 * written);
    // d_p couples the knots of its phase, no more, so kleg-ipm keeps its chain.
    const PhaseSpan& span = pp.layout.spans[static_cast<std::size_t>(p)];
    const StageSpan stages = pp.problem.stages().spans[static_cast<std::size_t>(j)];
    EXPECT_EQ(stages.first, span.first_interval);
    EXPECT_EQ(stages.last, span.end_interval);
  }
}

TEST(OptimizedDurations, GaitWideAndPerPhaseBoundsApply) {
  const PlanningProblem pp = problemFrom(quadrupedScenario(
      "  dt: 0.05\n"
      "  optimize_durations: {min: 0.1}\n"
      "  phases:\n"
      "    - {type: stance, duration: 0.2}\n"
      "    - {type: support, legs: [0, 3], duration: 0.3, min_duration: 0.25, max_duration: 0.4}\n"
      "    - {type: support, legs: [1, 2], duration: 0.3}\n"
      "    - {type: stance, duration: 0.2}\n"));
  const Eigen::VectorXd lower = pp.problem.variableLower().segment(pp.layout.duration, 4);
  const Eigen::VectorXd upper = pp.problem.variableUpper().segment(pp.layout.duration, 4);
  EXPECT_EQ(lower, Eigen::Vector4d(0.1, 0.25, 0.1, 0.1));
  EXPECT_EQ(upper, Eigen::Vector4d(0.4, 0.4, 0.6, 0.4));
}

TEST(OptimizedDurations, BoundsAtTheWrittenDurationsGiveTheFixedOptimum) {
  const PlanningProblem fixed = problemFrom(smallTrot());
  const PlanningProblem pinned = problemFrom(quadrupedScenario(
      "  dt: 0.05\n"
      "  optimize_durations: {}\n"
      "  phases:\n"
      "    - {type: stance, duration: 0.2, min_duration: 0.2, max_duration: 0.2}\n"
      "    - {type: support, legs: [0, 3], duration: 0.3, min_duration: 0.3, max_duration: 0.3}\n"
      "    - {type: support, legs: [1, 2], duration: 0.3, min_duration: 0.3, max_duration: 0.3}\n"
      "    - {type: stance, duration: 0.2, min_duration: 0.2, max_duration: 0.2}\n"));
  ASSERT_TRUE(pinned.layout.hasDurations());
  for (const std::string solver : {"ipopt", "kleg-ipm"}) {
    const SolverResult a = solved(fixed, solver), b = solved(pinned, solver);
    EXPECT_NEAR(b.objective, a.objective, 1e-9 * std::abs(a.objective)) << solver;
    const Plan plan = extractPlan(pinned, b.x);
    EXPECT_EQ(plan.durations, plan.written_durations) << solver;
    // The states are the fixed plan's, knot for knot.
    const Plan reference = extractPlan(fixed, a.x);
    for (std::size_t i = 0; i < plan.com.size(); ++i) {
      EXPECT_LT((plan.com[i] - reference.com[i]).norm(), 1e-6) << solver << " knot " << i;
      EXPECT_NEAR(plan.time[i], reference.time[i], 1e-12);
    }
  }
}

TEST(OptimizedDurations, ATrotWithTooShortASwingLengthensItAndLowersTheObjective) {
  const PlanningProblem fixed = problemFrom(hurriedTrot(""));
  const PlanningProblem pp = problemFrom(hurriedTrot(kOptimized));
  const SolverResult a = solved(fixed), b = solved(pp);
  EXPECT_LT(b.objective, 0.9 * a.objective);
  const Plan plan = extractPlan(pp, b.x);
  const Gait& gait = pp.scenario->gait;

  // The swing in which the body travels farthest lasts longer than written.
  double farthest = -1.0;
  std::size_t longest_step = 0;
  for (std::size_t p = 0; p < pp.layout.spans.size(); ++p) {
    const PhaseSpan& span = pp.layout.spans[p];
    if (gait.phases[p]->type() != "support") continue;
    const double travel = (plan.com[static_cast<std::size_t>(span.end_interval)] -
                           plan.com[static_cast<std::size_t>(span.first_interval)])
                              .head<2>()
                              .norm();
    if (travel > farthest) farthest = travel, longest_step = p;
  }
  ASSERT_GE(farthest, 0.0);
  EXPECT_GT(plan.durations[longest_step], 1.2 * plan.written_durations[longest_step]);

  // Bounds and the horizon hold; the knot times are the steps summed.
  const double total = std::accumulate(plan.durations.begin(), plan.durations.end(), 0.0);
  EXPECT_NEAR(total, gait.duration(), kTolerance);
  EXPECT_NEAR(plan.time.back(), gait.duration(), kTolerance);
  for (std::size_t p = 0; p < plan.durations.size(); ++p) {
    EXPECT_GE(plan.durations[p], gait.duration_bounds[p].min - kTolerance);
    EXPECT_LE(plan.durations[p], gait.duration_bounds[p].max + kTolerance);
  }
  EXPECT_LE(b.max_violation, kTolerance);

  // The plan obeys the dynamics with the optimized steps, and not with the written ones.
  EXPECT_LT(resimulationError(pp, plan), 1e-6);
  EXPECT_GT(resimulationWithWrittenSteps(pp, plan), 1e-2);
}

TEST(OptimizedDurations, EveryModelPlansWithOptimizedDurations) {
  const std::string inertia = "  inertia: [0.5, 1.3, 1.6]\n";
  for (const char* model : {"point_mass", "centroidal", "rigid_body"}) {
    SCOPED_TRACE(model);
    const std::string line = std::string("model: ") + model + "\n";
    const PlanningProblem fixed = problemFrom(hurriedTrot("", inertia, line));
    const PlanningProblem pp = problemFrom(hurriedTrot(kOptimized, inertia, line));
    const SolverResult a = solved(fixed), b = solved(pp);
    // The written durations are one of the plans it may choose.
    EXPECT_LT(b.objective, a.objective);
    const Plan plan = extractPlan(pp, b.x);
    EXPECT_LT(resimulationError(pp, plan), 1e-6);
  }
}

TEST(OptimizedDurations, APointMassWarmStartCarriesItsDurations) {
  const auto scenario = scenarioFrom(hurriedTrot(kOptimized));
  std::vector<PlanningProblem> problems = assembleModels(scenario, {Model::point_mass, Model::centroidal});
  const SolverResult relaxed = solved(problems[0]);
  const double cold = solved(problems[1]).objective;
  const Eigen::VectorXd guess = warmStartGuess(problems[0], relaxed.x, problems[1]);
  const int phases = static_cast<int>(problems[1].layout.spans.size());
  EXPECT_EQ(guess.segment(problems[1].layout.duration, phases), relaxed.x.segment(problems[0].layout.duration, phases));
  problems[1].problem.setInitialGuess(guess);
  EXPECT_NEAR(solved(problems[1]).objective, cold, 1e-6 * cold);
}

TEST(OptimizedDurations, TheTimedExamplesPlanBelowTheirFixedTwins) {
  for (const std::string name : {"quadruped_trot", "hexapod_wave"}) {
    SCOPED_TRACE(name);
    const std::string folder = std::string(KLEG_EXAMPLES_DIR) + "/";
    const auto timed = std::make_shared<Scenario>(loadScenarioFile(folder + name + "_timed.yaml"));
    const auto fixed = std::make_shared<Scenario>(loadScenarioFile(folder + name + ".yaml"));
    ASSERT_TRUE(timed->gait.optimizesDurations());
    ASSERT_FALSE(fixed->gait.optimizesDurations());
    EXPECT_EQ(timed->gait.intervalCount(), fixed->gait.intervalCount());
    const PlanningProblem a = assemble(fixed), b = assemble(timed);
    const SolverResult fixed_result = solved(a), timed_result = solved(b);
    EXPECT_LT(timed_result.objective, fixed_result.objective);
    EXPECT_LE(timed_result.iterations, 40);
    EXPECT_LT(resimulationError(b, extractPlan(b, timed_result.x)), 1e-6);
  }
}

TEST(OptimizedDurations, EverySolverReachesTheSameTimedOptimum) {
  const PlanningProblem pp = problemFrom(smallTrot() + kOptimized);
  const double reference = solved(pp, "ipopt").objective;
  for (const std::string& solver : solverNames()) {
    if (solver == "ipopt") continue;
    SCOPED_TRACE(solver);
    const SolverResult result = solveQuietly(pp, solver);
    EXPECT_TRUE(result.usable()) << result.brief();
    EXPECT_NEAR(result.objective, reference, 1e-4 * reference);
    EXPECT_LE(result.max_violation, 1e-5);
  }
}

}  // namespace
}  // namespace kleg::test
