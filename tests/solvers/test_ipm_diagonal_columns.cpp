/// kleg-ipm's diagonal columns (solvers/ipm/diagonal_columns.h): on a chain
/// whose rows are softened by L1 slack pairs, the bounded columns of one
/// Jacobian entry and no Hessian entry are found and no others; the fronts
/// leave them out and are narrower for it; and the solve that condenses
/// them takes the iterates of the same problem with the slacks in the fronts
/// (a zero-weight cost on them makes them not diagonal), to rounding, at
/// Ipopt's optimum, and allocates nothing in its iterations. A rigid-body window's held-foot slacks leave its fronts
/// as wide as those of the window without them.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/solvers/ipm/bounds.h"
#include "kleg/solvers/ipm/diagonal_columns.h"
#include "kleg/solvers/ipm/stage_analysis.h"
#include "kleg/solvers/ipm/staged_kkt.h"
#include "kleg/solvers/solver_registry.h"
#include "support/boxed_variables.h"
#include "support/polynomial_rows.h"
#include "support/test_scenarios.h"

/// Every operator new of the test program (test_ipm_solver.cpp counts them).
extern std::atomic<long> g_allocations;

namespace kleg::test {
namespace {

constexpr int kStages = 8;
constexpr double kPenalty = 0.5;  // ρ: below some rows' multipliers, so that their slacks take values

/// x_i, u_i of stage i at 2i, 2i + 1; the slack pair of stage i's reach row
/// at 2K + 2i, 2K + 2i + 1; the pair of the equality row on u_0 last.
int slackOf(int stage) { return 2 * kStages + 2 * stage; }
constexpr int kEqualityPair = 4 * kStages;
constexpr int kVariables = 4 * kStages + 2;

struct ChainOptions {
  bool slacks_in_hessian = false;  ///< a zero-weight cost on the slacks: none is diagonal
  bool first_slack_unbounded = false;
  bool second_slack_fixed = false;
};

/// x_{i+1} = x_i + 0.1 u_i + 0.05 x_i², each x_i + 0.2 x_i² in ±0.02 with an
/// L1 slack pair, u_0 = 0.8 with one too; x pulled to 1.2 sin(0.7 i).
Problem elasticChain(const ChainOptions& o = {}) {
  RowWriter row;
  for (int i = 0; i + 1 < kStages; ++i)
    row({{0, 2 * i + 2, 1.0, 0.0}, {0, 2 * i, -1.0, -0.05}, {0, 2 * i + 1, -0.1, 0.0}}, 0.0, 0.0);
  for (int i = 0; i < kStages; ++i)
    row({{0, 2 * i, 1.0, 0.2}, {0, slackOf(i), -1.0, 0.0}, {0, slackOf(i) + 1, 1.0, 0.0}}, -0.02, 0.02);
  row({{0, 1, 1.0, 0.0}, {0, kEqualityPair, -1.0, 0.0}, {0, kEqualityPair + 1, 1.0, 0.0}}, 0.8, 0.8);
  std::vector<std::unique_ptr<ConstraintBlock>> blocks;
  blocks.push_back(std::make_unique<PolynomialRows>(row.terms, row.bounds));

  VariableBlock states = boxedVariables("x", 2 * kStages);
  VariableBlock slacks = boxedVariables("s", 2 * kStages + 2);
  slacks.offset = 2 * kStages;
  slacks.lower.setZero();
  slacks.upper.setConstant(HUGE_VAL);
  if (o.first_slack_unbounded) slacks.lower[0] = -HUGE_VAL;
  if (o.second_slack_fixed) slacks.upper[1] = 0.0;

  QuadraticCost pull{"pull", CostTerm::kOther, 1.0, {}, {}};
  for (int i = 0; i < kStages; ++i) {
    const double target[2] = {1.2 * std::sin(0.7 * i), 0.0};
    pull.addTracking(2 * i, target, 2);
  }
  std::vector<QuadraticCost> costs{pull};
  if (o.slacks_in_hessian) {
    QuadraticCost zero{"zero", CostTerm::kOther, 0.0, {}, {}};
    const std::vector<double> targets(2 * kStages + 2, 0.0);
    zero.addTracking(2 * kStages, targets.data(), 2 * kStages + 2);
    costs.push_back(zero);
  }
  Problem problem({states, slacks}, std::move(blocks), costs);
  StageMap map = StageMap::unknown(kVariables, kStages);
  for (int i = 0; i < kStages; ++i)
    for (const int j : {2 * i, 2 * i + 1, slackOf(i), slackOf(i) + 1}) map.spans[j] = StageSpan{i, i};
  map.spans[kEqualityPair] = map.spans[kEqualityPair + 1] = StageSpan{0, 0};
  problem.setStages(map);
  Eigen::VectorXd penalty = Eigen::VectorXd::Zero(kVariables);
  penalty.tail(2 * kStages + 2).setConstant(kPenalty);
  problem.setLinearCost(penalty);
  return problem;
}

std::vector<char> noneFixed(const Problem& problem) {
  return std::vector<char>(static_cast<std::size_t>(problem.variableCount()), 0);
}

std::vector<int> columnsOf(const std::vector<DiagonalColumn>& found) {
  std::vector<int> columns;
  for (const DiagonalColumn& c : found) columns.push_back(c.column);
  return columns;
}

TEST(IpmDiagonalColumns, TheBoundedSlacksOfOneRowAndNoHessianAreFoundAndNothingElse) {
  const Problem problem = elasticChain();
  const std::vector<DiagonalColumn> found = diagonalColumns(problem, noneFixed(problem));
  std::vector<int> slacks;
  for (int j = 2 * kStages; j < kVariables; ++j) slacks.push_back(j);
  EXPECT_EQ(columnsOf(found), slacks);
  // Each is named with its row and its entry of the pattern.
  for (const DiagonalColumn& c : found) {
    EXPECT_EQ(problem.jacobianPattern().cols[c.entry], c.column);
    EXPECT_EQ(problem.jacobianPattern().rows[c.entry], c.row);
  }
  EXPECT_EQ(found.front().row, kStages - 1);  // stage 0's reach row, after the K − 1 dynamics rows
  EXPECT_EQ(found.back().row, 2 * kStages - 1);

  // A Hessian entry (even of zero weight), no bound, or a fixed value: not diagonal.
  EXPECT_TRUE(diagonalColumns(elasticChain({true, false, false}), noneFixed(problem)).empty());
  ChainOptions unbounded_fixed{false, true, true};
  const Problem other = elasticChain(unbounded_fixed);
  std::vector<char> fixed = noneFixed(other);
  fixed[slackOf(0) + 1] = 1;  // x_L = x_U = 0
  slacks.erase(slacks.begin(), slacks.begin() + 2);
  EXPECT_EQ(columnsOf(diagonalColumns(other, fixed)), slacks);
}

TEST(IpmDiagonalColumns, TheFrontsLeaveThemOutAndAreNarrowerForIt) {
  const Problem condensed = elasticChain(), carried = elasticChain({true, false, false});
  const StagedKkt without(condensed, noneFixed(condensed)), with(carried, noneFixed(carried));
  EXPECT_EQ(without.diagonalColumns().size(), static_cast<std::size_t>(2 * kStages + 2));
  EXPECT_TRUE(with.diagonalColumns().empty());
  // Stage 0 pivots on x_0, u_0 and four slacks when they are carried.
  EXPECT_LE(without.widestFront() + 4, with.widestFront());
  // The analysis is made for the columns it condenses: not for the twin.
  EXPECT_FALSE(without.madeFor(carried, noneFixed(carried)));
  EXPECT_FALSE(without.madeFor(elasticChain({false, true, false}), noneFixed(condensed)));
  EXPECT_TRUE(without.madeFor(elasticChain(), noneFixed(condensed)));
}

TEST(IpmDiagonalColumns, CondensingThemKeepsTheIteratesOfTheSolveThatCarriesThem) {
  SolverOptions options;
  options.name = "kleg-ipm";
  options.verbose = false;
  const Problem condensed = elasticChain(), carried = elasticChain({true, false, false});
  const SolverResult a = makeSolver("kleg-ipm")->solve(condensed, options);
  const SolverResult b = makeSolver("kleg-ipm")->solve(carried, options);
  ASSERT_TRUE(a.converged()) << a.brief();
  ASSERT_TRUE(b.converged()) << b.brief();
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_NEAR(a.objective, b.objective, 1e-10 * std::abs(b.objective));
  EXPECT_LE((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-8);
  // The penalty is below some rows' multipliers: their slacks take value,
  // on reach rows and on the equality row alike.
  double largest = 0.0;
  for (int i = 0; i < kStages; ++i) largest = std::max({largest, a.x[slackOf(i)], a.x[slackOf(i) + 1]});
  EXPECT_GT(largest, 1e-2);
  EXPECT_GT(a.x[kEqualityPair] + a.x[kEqualityPair + 1], 0.1);
  const SolverOptions reference = [&] {
    SolverOptions r = options;
    r.name = "ipopt";
    r.tolerance = 1e-9;
    return r;
  }();
  const SolverResult ipopt = makeSolver("ipopt")->solve(condensed, reference);
  ASSERT_TRUE(ipopt.converged()) << ipopt.brief();
  EXPECT_NEAR(a.objective, ipopt.objective, 1e-6 * std::abs(ipopt.objective));
}

TEST(IpmDiagonalColumns, CondensingThemAllocatesNothingInTheIterations) {
  const Problem problem = elasticChain();
  const auto allocationsWithin = [&](int iterations) {
    SolverOptions options;
    options.name = "kleg-ipm";
    options.verbose = false;
    options.max_iterations = iterations;
    const long before = g_allocations.load();
    const SolverResult result = makeSolver("kleg-ipm")->solve(problem, options);
    EXPECT_EQ(result.iterations, iterations) << result.brief();
    return g_allocations.load() - before;
  };
  allocationsWithin(1);  // what a first solve of the process sets up once
  EXPECT_EQ(allocationsWithin(1), allocationsWithin(4));
}

/// The rigid-body trot's window from interval 12, 15 intervals long, leg 0
/// held from its start with its reach rows elastic or not.
PlanningProblem heldWindow(bool elastic) {
  const auto plan = scenarioFrom("model: rigid_body\n" + quadrupedRobot(30.0, "  inertia: [0.5, 1.3, 1.6]\n") +
                                 "task: {start: [0.0, 0.0], goal: [0.6, 0.0]}\ngait:\n" + threeCycleTrotGait());
  auto w = std::make_shared<Scenario>(*plan);
  const Leg& leg = plan->robot.legs[0];
  w->task.start_time = 12 * plan->gait.dt;
  w->task.end_time = 27 * plan->gait.dt;
  w->task.start_state.com = Eigen::Vector3d(0.12, 0.0, 0.45);
  w->task.stance_feet = {{0, Eigen::Vector3d(0.12 + leg.nominal.x(), leg.nominal.y(), 0.0)}};
  w->task.elastic_start = elastic;
  return assemble(w);
}

TEST(IpmDiagonalColumns, AWindowsHeldFootSlacksLeaveItsFrontsAsWideAsWithout) {
  const PlanningProblem elastic = heldWindow(true), plain = heldWindow(false);
  ASSERT_FALSE(elastic.layout.start_slacks.empty());
  const auto fixedOf = [](const Problem& p) { return fixedVariables(p.variableLower(), p.variableUpper()); };
  const StagedKkt condensed(elastic.problem, fixedOf(elastic.problem)), hard(plain.problem, fixedOf(plain.problem));
  EXPECT_EQ(condensed.diagonalColumns().size(), 2 * elastic.layout.start_slacks.size());
  EXPECT_EQ(condensed.widestFront(), hard.widestFront());
  EXPECT_EQ(condensed.frontCount(), hard.frontCount());
  // Carried in the fronts, the three pairs of a held knot widen its stage's front by 6.
  EXPECT_EQ(analyseStages(elastic.problem, fixedOf(elastic.problem)).widestFront(), hard.widestFront() + 6);
}

}  // namespace
}  // namespace kleg::test
