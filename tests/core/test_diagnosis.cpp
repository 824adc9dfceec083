/// The diagnosis of an infeasible solve: the elastic problem (its rows,
/// slacks, penalty, stages and derivatives) and, on each infeasible case of
/// the example trot, the family it names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "kleg/core/diagnosis/diagnosis.h"
#include "kleg/core/input/error.h"
#include "kleg/core/diagnosis/elastic_problem.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "support/derivative_check.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

const std::string kTrot = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";

PlanningProblem trotWith(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"solver.name=kleg-ipm", "solver.verbose=false"});
  return assemble(std::make_shared<Scenario>(loadScenarioFile(kTrot, overrides)));
}

/// The failed solve and its diagnosis, both by kleg-ipm, as kleg plan runs them.
struct Diagnosed {
  SolverResult failed;
  Diagnosis diagnosis;
};

Diagnosed diagnosed(const PlanningProblem& pp) {
  const SolverOptions options = pp.scenario->solver;
  Diagnosed d;
  d.failed = makeSolver("kleg-ipm")->solve(pp.problem, options);
  EXPECT_TRUE(needsDiagnosis(pp, d.failed)) << d.failed.brief();
  d.diagnosis = diagnose(pp, d.failed, options,
                         [&](const Problem& problem, const SolverOptions& elastic, const Eigen::VectorXd& x) {
                           EXPECT_EQ(elastic.max_iterations, std::max(3 * d.failed.iterations, 50));
                           EXPECT_EQ(x, problem.initialGuess());
                           StartPoint start;
                           start.x = x;
                           return makeSolver("kleg-ipm")->solveFrom(problem, elastic, start);
                         });
  EXPECT_EQ(d.diagnosis.status, SolverStatus::kConverged) << diagnosisText(d.diagnosis);
  EXPECT_LE(d.diagnosis.iterations, std::max(3 * d.failed.iterations, 50));
  return d;
}


/// The family the diagnosis blames most.
std::string blamed(const Diagnosis& d) { return d.findings.empty() ? "" : d.findings.front().family; }

TEST(ElasticProblem, KeepsTheDynamicsAndTheInitialStateHardAndGivesEveryOtherRowSlack) {
  const PlanningProblem pp = problemFrom(smallTrot());
  const ElasticProblem elastic = elasticProblem(pp);
  const Problem& problem = elastic.problem;
  EXPECT_EQ(elastic.slack_offset, pp.problem.variableCount());
  ASSERT_EQ(problem.variableCount(), elastic.slack_offset + static_cast<int>(elastic.slacks.size()));
  std::set<std::string> slack_blocks;
  for (const SlackVariable& s : elastic.slacks) {
    const ConstraintBlock& block = *problem.constraintBlocks()[s.block];
    slack_blocks.insert(block.name());
    EXPECT_NE(s.family, Family::kHard);
    // One slack per finite side of its row.
    EXPECT_TRUE(std::isfinite(s.sign > 0 ? block.upper()[s.row] : block.lower()[s.row])) << block.name();
    EXPECT_GT(s.scale, 0.0);
  }
  EXPECT_EQ(slack_blocks.count("dynamics"), 0u);
  EXPECT_EQ(slack_blocks.count("initial state"), 0u);
  EXPECT_EQ(slack_blocks.count("friction"), 1u);
  EXPECT_EQ(slack_blocks.count("reachability"), 1u);
  EXPECT_EQ(slack_blocks.count("final state"), 1u);
  // The objective: the plan's, small, and c ≥ 0 on the slacks only.
  const Eigen::VectorXd& c = problem.linearCost();
  ASSERT_EQ(c.size(), problem.variableCount());
  EXPECT_EQ(c.head(elastic.slack_offset).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(c.tail(c.size() - elastic.slack_offset).minCoeff(), 0.0);
  ASSERT_EQ(problem.costBlocks().size(), pp.problem.costBlocks().size());
  for (std::size_t k = 0; k < problem.costBlocks().size(); ++k)
    EXPECT_DOUBLE_EQ(problem.costBlocks()[k].weight, kElasticObjectiveWeight * pp.problem.costBlocks()[k].weight);
}

TEST(ElasticProblem, TurnsTheForceBoundIntoRowsWithSlack) {
  const PlanningProblem pp = problemFrom(smallTrot());  // a robot without max_normal_force
  const PlanningProblem limited =
      problemFrom(quadrupedRobot(30.0, "  max_normal_force: 200\n") + "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\n" +
                  "gait:\n" + smallTrotGait());
  EXPECT_EQ(elasticProblem(pp).force_limit_block, -1);
  const ElasticProblem elastic = elasticProblem(limited);
  ASSERT_GE(elastic.force_limit_block, 0);
  const ConstraintBlock& rows = *elastic.problem.constraintBlocks()[static_cast<std::size_t>(elastic.force_limit_block)];
  EXPECT_EQ(rows.name(), kForceLimitBlock);
  int bounded = 0;
  for (int j = 0; j < limited.problem.variableCount(); ++j)
    if (std::isfinite(limited.problem.variableUpper()[j])) {
      ++bounded;
      EXPECT_FALSE(std::isfinite(elastic.problem.variableUpper()[j])) << limited.problem.variableName(j);
    }
  EXPECT_EQ(rows.rows(), bounded);
  EXPECT_EQ(rows.upper()[0], 200.0);
  int force_slacks = 0;
  for (const SlackVariable& s : elastic.slacks) force_slacks += s.family == Family::kForceLimit;
  EXPECT_EQ(force_slacks, bounded);
}

TEST(ElasticProblem, StartsWithEachSlackTakingItsRowsExcessSoThatOnlyHardRowsAreViolated) {
  const PlanningProblem pp = trotWith({"environment.friction=0.05"});
  const ElasticProblem elastic = elasticProblem(pp);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Eigen::VectorXd x = pp.problem.initialGuess();
  for (int j = 0; j < x.size(); ++j) x[j] += u(rng);
  const Eigen::VectorXd start = elasticStart(elastic, x);
  EXPECT_EQ(start.head(x.size()), x);
  EXPECT_GE(start.tail(start.size() - x.size()).minCoeff(), 0.0);
  const Eigen::VectorXd rows = elastic.problem.rowViolations(start.data());
  for (std::size_t b = 0; b < elastic.problem.constraintBlocks().size(); ++b) {
    const ConstraintBlock& block = *elastic.problem.constraintBlocks()[b];
    if (familyOf(block.name()) == Family::kHard) continue;
    EXPECT_LT(rows.segment(elastic.problem.constraintOffset(b), block.rows()).maxCoeff(), 1e-9) << block.name();
  }
}

TEST(ElasticProblem, GivesEachSlackTheStagesOfItsRowsVariables) {
  const PlanningProblem pp = trotWith({"robot.max_normal_force=130"});
  const ElasticProblem elastic = elasticProblem(pp);
  const StageMap& plan = pp.problem.stages();
  const StageMap& stages = elastic.problem.stages();
  ASSERT_EQ(stages.stage_count, plan.stage_count);
  for (int j = 0; j < elastic.slack_offset; ++j) {
    EXPECT_EQ(stages.spans[static_cast<std::size_t>(j)].first, plan.spans[static_cast<std::size_t>(j)].first);
    EXPECT_EQ(stages.spans[static_cast<std::size_t>(j)].last, plan.spans[static_cast<std::size_t>(j)].last);
  }
  // A force limit row's slack lives at its force's stage, a stage variable.
  for (std::size_t k = 0; k < elastic.slacks.size(); ++k) {
    const SlackVariable& s = elastic.slacks[k];
    if (static_cast<int>(s.block) != elastic.force_limit_block) continue;
    const int force = elastic.problem.constraintBlocks()[s.block]->describeRow(s.row).variable;
    const StageSpan span = stages.spans[static_cast<std::size_t>(elastic.slack_offset) + k];
    EXPECT_FALSE(span.coupling());
    EXPECT_EQ(span.first, plan.spans[static_cast<std::size_t>(force)].first);
  }
}

TEST(ElasticProblem, DerivativesMatchCentralDifferences) {
  const PlanningProblem pp = problemFrom(quadrupedRobot(30.0, "  max_normal_force: 200\n") +
                                         "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\n"
                                         "environment: {terrain: {type: rough, amplitude: 0.03, wavelength: 0.4}}\n"
                                         "planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}\n"
                                         "gait:\n" +
                                         smallTrotGait(0.1));
  const ElasticProblem elastic = elasticProblem(pp);
  const Problem& problem = elastic.problem;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x = problem.initialGuess();
  for (int j = 0; j < x.size(); ++j) x[j] += 0.05 * unit(rng);
  Eigen::VectorXd lambda(problem.constraintCount());
  for (int r = 0; r < lambda.size(); ++r) lambda[r] = unit(rng);
  expectDerivativesMatchCentralDifferences(problem, x, 0.7, lambda, 1e-6, 1e-5);
}

TEST(ConstraintFamily, NamesEveryBlockOfTheModelAndTheForceLimitInsideTheFrictionBlock) {
  EXPECT_EQ(familyOf("dynamics"), Family::kHard);
  EXPECT_EQ(familyOf("orientation dynamics"), Family::kHard);
  EXPECT_EQ(familyOf("initial state"), Family::kHard);
  EXPECT_EQ(familyOf("friction", "μ f_n ≥ f_t1"), Family::kFriction);
  EXPECT_EQ(familyOf("friction", "f_n ≤ f_max"), Family::kForceLimit);
  EXPECT_EQ(familyOf(kForceLimitBlock), Family::kForceLimit);
  EXPECT_EQ(familyOf("swing reachability"), Family::kReach);
  EXPECT_EQ(familyOf("final state"), Family::kFinalState);
  EXPECT_EQ(familyOf("apex height"), Family::kOther);
  EXPECT_STREQ(traitsOf(Family::kFriction).parameter, "environment.friction");
}

TEST(Diagnosis, OptionsAllowThreeTimesTheFailedSolvesIterationsAndAtLeastFifty) {
  SolverOptions options;
  SolverResult failed;
  failed.iterations = 10;
  EXPECT_EQ(diagnosisOptions(options, failed).max_iterations, 50);
  failed.iterations = 40;
  EXPECT_EQ(diagnosisOptions(options, failed).max_iterations, 120);
  EXPECT_FALSE(diagnosisOptions(options, failed).verbose);
}

TEST(Diagnosis, TheTextSaysWhenTheElasticSolveDidNotConverge) {
  Diagnosis d;
  d.solver = "kleg-ipm";
  d.status = SolverStatus::kMaxIterations;
  d.iterations = 50;
  DiagnosisFinding f;
  f.text = "the friction pyramid of LF needs 0.07 N/N more";
  d.findings.push_back(f);
  const std::string text = diagnosisText(d);
  EXPECT_EQ(text.rfind("diagnosis (the elastic problem, kleg-ipm: max_iterations after 50 iterations", 0), 0u) << text;
  EXPECT_NE(text.find("it did not converge"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  the friction pyramid of LF needs 0.07 N/N more\n"), std::string::npos) << text;
  d.status = SolverStatus::kConverged;
  EXPECT_EQ(diagnosisText(d).find("did not converge"), std::string::npos);
}

TEST(Diagnosis, AConvergedSolveNeedsNone) {
  const PlanningProblem pp = problemFrom(smallTrot());
  const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, pp.scenario->solver);
  ASSERT_TRUE(result.converged()) << result.brief();
  EXPECT_FALSE(needsDiagnosis(pp, result));
}

// The infeasible cases of the example trot. Each passes the scenario's
// pre-checks and reaches the solve, as kleg plan would.

TEST(Diagnosis, AHeavyRobotNamesTheForceLimit) {
  const Diagnosed d = diagnosed(trotWith({"robot.mass=175"}));
  ASSERT_FALSE(d.diagnosis.findings.empty()) << diagnosisText(d.diagnosis);
  EXPECT_EQ(blamed(d.diagnosis), "normal force limit") << diagnosisText(d.diagnosis);
  const DiagnosisFinding& f = d.diagnosis.findings.front();
  EXPECT_EQ(f.parameter, "robot.max_normal_force");
  EXPECT_GT(f.needed, 800.0);
}

TEST(Diagnosis, ALowForceLimitNamesItWithTheForceItNeeds) {
  const Diagnosed d = diagnosed(trotWith({"robot.max_normal_force=130"}));
  EXPECT_EQ(blamed(d.diagnosis), "normal force limit") << diagnosisText(d.diagnosis);
  const DiagnosisFinding& f = d.diagnosis.findings.front();
  // Two feet carry m g = 294 N in the trot: each needs about half of it.
  EXPECT_GT(f.needed, 130.0);
  EXPECT_LT(f.needed, 400.0);
  EXPECT_EQ(f.legs.size(), 4u);
}

TEST(Diagnosis, LowFrictionNamesTheFrictionPyramidWithTheFrictionItNeeds) {
  const Diagnosed d = diagnosed(trotWith({"environment.friction=0.05"}));
  EXPECT_EQ(blamed(d.diagnosis), "friction pyramid") << diagnosisText(d.diagnosis);
  const DiagnosisFinding& f = d.diagnosis.findings.front();
  EXPECT_EQ(f.parameter, "environment.friction");
  EXPECT_GT(f.needed, 0.05);
  EXPECT_LT(f.needed, 0.7);  // the example's μ walks
  EXPECT_NE(f.text.find("raise environment.friction to at least"), std::string::npos) << f.text;
}

TEST(Diagnosis, AFarGoalNamesTheReachOrTheFinalState) {
  const Diagnosed d = diagnosed(trotWith({"task.goal=[5.0, 0.0]"}));
  const std::string family = blamed(d.diagnosis);
  EXPECT_TRUE(family == "reach box" || family == "final state") << diagnosisText(d.diagnosis);
}

TEST(Diagnosis, ALegThatCannotReachTheGroundIsRefusedBeforeTheSolve) {
  // The reach pre-check (core/scenario/reach_check.h) finds it on loading,
  // naming the key, so no solve needs a diagnosis.
  try {
    (void)trotWith({"robot.nominal_height=0.7"});
    ADD_FAILURE() << "planned a CoM 0.7 m above the ground with feet that reach 0.55 m";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "robot.nominal_height");
    EXPECT_NE(std::string(e.what()).find("cannot touch the ground at t = 0 s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kleg::test
