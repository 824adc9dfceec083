/// kleg-ipm: it reaches Ipopt's optimum on every example and on generated
/// gaits of one to eight legs, restarts from its own primal-dual point,
/// ends a stall with the rows met to rounding `acceptable` (an infeasible
/// flight still `infeasible`), counts restoration's iterations against the
/// limit,
/// and its staged factorization solves the condensed Newton system exactly,
/// with fronts as wide for a fine grid as for a coarse one — also where a
/// row joins distant stages and a variable has no stage; on a hand-made
/// problem the condensed and the split fronts each solve as a dense LDLᵀ,
/// agree with each other, refuse a matrix that is not positive definite
/// and have the hand-counted fronts; the analysis kept from a solve serves
/// the next Problem of the same patterns and no other, and a solve in
/// another thread leaves it kept.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "kleg/phases/gait_builder.h"
#include "kleg/solvers/ipm/condensed_fronts.h"
#include "kleg/solvers/ipm/derivatives.h"
#include "kleg/solvers/ipm/ipm_solver.h"
#include "kleg/solvers/ipm/jacobian_order.h"
#include "kleg/solvers/ipm/kkt_cache.h"
#include "kleg/solvers/ipm/split_fronts.h"
#include "kleg/solvers/ipm/stage_analysis.h"
#include "kleg/solvers/ipm/staged_kkt.h"
#include "solvers/jump_plugin.h"
#include "support/boxed_variables.h"
#include "support/polynomial_rows.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"
#include "support/example_scenarios.h"

/// Every operator new of the process, counted: a solve that allocates in
/// its iteration loop allocates more the more iterations it takes. Every
/// plain and array form, throwing or not, is replaced with its delete, so
/// that none pairs a malloc with another allocator's release (AddressSanitizer
/// replaces the forms left out, and would see new freed by free). The aligned
/// forms stay the library's, new and delete alike.
std::atomic<long> g_allocations{0};

namespace {
void* countedAllocation(std::size_t size) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* countedOrThrow(std::size_t size) {
  if (void* p = countedAllocation(size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return countedOrThrow(size); }
void* operator new[](std::size_t size) { return countedOrThrow(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return countedAllocation(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return countedAllocation(size); }
// The forms above take their memory from malloc, so free is their match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace kleg::test {
namespace {

constexpr double kRelativeObjective = 1e-6;
/// The reference: Ipopt far inside the tolerance, so that its own stopping
/// point (up to 1e-6 from the optimum at the scenarios' tolerance) does not
/// count as a difference.
constexpr double kReferenceTolerance = 1e-8;

double ipoptOptimum(const Problem& problem, const SolverOptions& scenario_options) {
  SolverOptions options = scenario_options;
  options.tolerance = kReferenceTolerance;
  const SolverResult reference = makeSolver("ipopt")->solve(problem, options);
  EXPECT_TRUE(reference.converged()) << reference.brief();
  return reference.objective;
}

void expectIpoptsOptimum(const PlanningProblem& pp) {
  const SolverOptions options = quietOptions(pp);
  const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, options);
  ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  EXPECT_LE(result.max_violation, options.tolerance);
  const double optimum = ipoptOptimum(pp.problem, options);
  EXPECT_NEAR(result.objective, optimum, kRelativeObjective * std::abs(optimum)) << result.brief();
}

TEST(IpmSolver, ReachesIpoptsOptimumOnEveryExample) {
  loadPhasePlugin(jumpPlugin(), SourceLocation{"--plugin", 0});
  const std::vector<std::filesystem::path> examples = loadableExamples();
  for (const std::filesystem::path& example : examples) {
    SCOPED_TRACE(example.filename().string());
    auto scenario = std::make_shared<Scenario>(loadScenarioFile(example.string(), {kUnhurriedPlanner}));
    expectIpoptsOptimum(assemble(scenario));
  }
  EXPECT_GE(examples.size(), 16u);
}

/// K legs on an ellipse around the body, each with room to step.
std::string robotWithLegs(int K) {
  std::string legs;
  for (int leg = 0; leg < K; ++leg) {
    const double angle = K == 1 ? 0.0 : 2.0 * M_PI * (leg + 0.5) / K;
    const double x = K == 1 ? 0.0 : 0.3 * std::cos(angle), y = K == 1 ? 0.0 : 0.2 * std::sin(angle);
    legs += "    - {name: L" + std::to_string(leg) + ", nominal: [" + std::to_string(x) + ", " + std::to_string(y) +
            ", -0.4], range: [0.12, 0.08, 0.08]}\n";
  }
  return "robot:\n  mass: 20.0\n  nominal_height: 0.4\n  legs:\n" + legs;
}

TEST(IpmSolver, ReachesIpoptsOptimumOnGeneratedGaitsOfOneToEightLegs) {
  for (int K = 1; K <= 8; ++K) {
    // One leg hops; more legs walk the wave, even counts also alternate.
    std::vector<std::string> patterns{K == 1 ? "{type: hop, cycles: 2, swing: 0.2, stance: 0.2, settle: 0.2}"
                                             : "{type: wave, cycles: 1, swing: 0.1, stance: 0.0, settle: 0.1}"};
    if (K % 2 == 0) patterns.push_back("{type: alternating, cycles: 2, swing: 0.15, stance: 0.0, settle: 0.1}");
    for (const std::string& pattern : patterns) {
      SCOPED_TRACE("K = " + std::to_string(K) + ", " + pattern);
      const std::string yaml = robotWithLegs(K) + "task: {start: [0.0, 0.0], goal: [" + (K == 1 ? "0.0" : "0.15") +
                               ", 0.0]}\ngait:\n  dt: 0.05\n  pattern: " + pattern + "\n";
      expectIpoptsOptimum(problemFrom(yaml));
    }
  }
}

TEST(IpmSolver, RestartedFromItsOwnPointItConvergesAtOnceToTheSamePlan) {
  const PlanningProblem pp = problemFrom(smallTrot(0.05));
  const IpmSolver solver;
  StartPoint end;
  const SolverResult first = solver.solveFrom(pp.problem, quietOptions(pp), nullptr, &end);
  ASSERT_TRUE(first.converged()) << first.brief();
  ASSERT_EQ(end.x.size(), pp.problem.variableCount());
  EXPECT_EQ(end.x, first.x);
  const SolverResult again = solver.solveFrom(pp.problem, quietOptions(pp), &end, nullptr);
  ASSERT_TRUE(again.converged()) << again.brief();
  EXPECT_LE(again.iterations, 1);
  EXPECT_LT(again.iterations, first.iterations);
  EXPECT_NEAR(again.objective, first.objective, 1e-9 * std::abs(first.objective));
}

TEST(IpmSolver, ItsIterationsAllocateNothing) {
  const PlanningProblem pp = problemFrom(smallTrot(0.05));
  const auto allocationsWithin = [&](int iterations) {
    SolverOptions options = quietOptions(pp);
    options.max_iterations = iterations;
    const long before = g_allocations.load();
    const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, options);
    EXPECT_EQ(result.iterations, iterations) << result.brief();
    return g_allocations.load() - before;
  };
  allocationsWithin(1);  // what a first solve of the process sets up once
  EXPECT_EQ(allocationsWithin(1), allocationsWithin(4));
}

TEST(IpmSolver, AStartOfTheWrongSizeIsRefused) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  StartPoint start;
  start.x = pp.problem.initialGuess();
  const SolverResult result = IpmSolver().solveFrom(pp.problem, quietOptions(pp), &start, nullptr);
  EXPECT_EQ(result.status, SolverStatus::kError);
  EXPECT_NE(result.message.find("start point"), std::string::npos) << result.message;
  EXPECT_EQ(result.iterations, 0);
}

/// The Problem of `rows` over the variables `map` stages, each pulled
/// towards sin(0.7 j).
Problem polynomialProblem(const RowWriter& rows, const StageMap& map) {
  const int n = static_cast<int>(map.spans.size());
  std::vector<std::unique_ptr<ConstraintBlock>> blocks;
  blocks.push_back(std::make_unique<PolynomialRows>(rows.terms, rows.bounds));
  QuadraticCost cost{"pull", CostTerm::kOther, 1.0, {}, {}};
  for (int j = 0; j < n; ++j) {
    const double target = std::sin(0.7 * j);
    cost.addTracking(j, &target, 1);
  }
  Problem problem({boxedVariables("x", n)}, std::move(blocks), {cost});
  problem.setStages(map);
  return problem;
}

/// A chain of `stages` stages of two variables each, linked stage to stage,
/// plus a row that joins the first stage to the last, a coupling variable
/// over stages 2–5 and a variable of no stage.
Problem chainProblem(int stages) {
  const int n = 2 * stages + 2;
  const int coupling = 2 * stages, stageless = 2 * stages + 1;
  RowWriter row;
  for (int i = 0; i + 1 < stages; ++i)
    row({{0, 2 * i + 2, 1.0, 0.0}, {0, 2 * i, -1.0, 0.0}, {0, 2 * i + 1, -0.1, 0.05}}, 0.0, 0.0);
  for (int i = 0; i < stages; ++i) row({{0, 2 * i + 1, 1.0, 0.3}, {0, 2 * i, 0.2, 0.0}}, -1.0, 1.5);
  row({{0, 0, 1.0, 0.0}, {0, 2 * (stages - 1), 1.0, 0.0}, {0, coupling, 1.0, 0.0}}, 1.0, 1.0);
  for (int i = 2; i <= 5; ++i) row({{0, 2 * i + 1, 1.0, 0.0}, {0, coupling, -1.0, 0.0}}, -HUGE_VAL, 0.5);
  row({{0, stageless, 1.0, 0.0}, {0, stages, -1.0, 0.0}}, 0.5, 0.5);
  StageMap map = StageMap::unknown(n, stages);
  for (int i = 0; i < stages; ++i) map.spans[2 * i] = map.spans[2 * i + 1] = StageSpan{i, i};
  map.spans[coupling] = StageSpan{2, 5};
  return polynomialProblem(row, map);
}

/// M = H + diag(d) + Jᵀ diag(w) J, dense, from the same values.
Eigen::MatrixXd denseCondensed(const Problem& problem, const std::vector<double>& h, const std::vector<double>& j,
                               const Eigen::VectorXd& d, const Eigen::VectorXd& w) {
  const int n = problem.variableCount();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(problem.constraintCount(), n), M = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < problem.jacobianPattern().nonZeros(); ++k)
    J(problem.jacobianPattern().rows[k], problem.jacobianPattern().cols[k]) += j[k];
  for (int k = 0; k < problem.hessianPattern().nonZeros(); ++k) {
    const int a = problem.hessianPattern().rows[k], b = problem.hessianPattern().cols[k];
    M(a, b) += h[k];
    if (a != b) M(b, a) += h[k];
  }
  M += d.asDiagonal();
  M += J.transpose() * w.asDiagonal() * J;
  return M;
}

void expectExactSolve(const Problem& problem, FrontForm form = FrontForm::kCheapest) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int n = problem.variableCount(), m = problem.constraintCount();
  std::vector<double> h(static_cast<std::size_t>(problem.hessianPattern().nonZeros())),
      j(static_cast<std::size_t>(problem.jacobianPattern().nonZeros()));
  for (double& v : h) v = uniform(random);
  for (double& v : j) v = uniform(random);
  Eigen::VectorXd d(n), w(m), b(n);
  for (int k = 0; k < n; ++k) d[k] = 5.0 + uniform(random), b[k] = uniform(random);
  // Row weights from 1 to 1e6, an equality row's 1e9 and a row left out.
  for (int r = 0; r < m; ++r) w[r] = r % 7 == 3 ? 1e9 : r % 11 == 5 ? 0.0 : std::pow(10.0, 3.0 * (uniform(random) + 1.0));
  StagedKkt kkt(problem, std::vector<char>(static_cast<std::size_t>(n), 0), form);
  ASSERT_TRUE(kkt.factor(h.data(), j.data(), d, w));
  const Eigen::MatrixXd M = denseCondensed(problem, h, j, d, w);
  const Eigen::VectorXd expected = M.llt().solve(b);
  Eigen::VectorXd x = b;
  kkt.solve(x);
  if (form == FrontForm::kSplit) {
    EXPECT_TRUE(kkt.factoredSplit());
  }
  // The 1e9 weight makes M ill-conditioned: the dense solve too is good to about 1e-9.
  EXPECT_LE((x - expected).norm(), 1e-8 * expected.norm());
  EXPECT_LE((M * x - b).norm(), 1e-9 * b.norm() * M.norm());

  // An indefinite matrix is said to be one.
  for (int k = 0; k < n; ++k) d[k] = -50.0;
  EXPECT_FALSE(kkt.factor(h.data(), j.data(), d, Eigen::VectorXd::Zero(m)));
}

TEST(StagedKkt, SolvesTheCondensedSystemOfATrotExactly) { expectExactSolve(problemFrom(smallTrot(0.1)).problem); }

TEST(StagedKkt, SplitFrontsSolveTheCondensedSystemExactly) {
  expectExactSolve(problemFrom(smallTrot(0.1)).problem, FrontForm::kSplit);
  expectExactSolve(chainProblem(12), FrontForm::kSplit);
}

TEST(StagedKkt, SolvesExactlyWhereARowJoinsDistantStagesAndAVariableHasNone) {
  expectExactSolve(chainProblem(12));
}

TEST(StagedKkt, FrontsAreAsWideForAFineGridAsForACoarseOne) {
  const auto widest = [](const Problem& problem) {
    return StagedKkt(problem, std::vector<char>(static_cast<std::size_t>(problem.variableCount()), 0)).widestFront();
  };
  const PlanningProblem coarse = problemFrom(smallTrot(0.05)), fine = problemFrom(smallTrot(0.0125));
  EXPECT_EQ(StagedKkt(fine.problem, std::vector<char>(fine.problem.variableCount(), 0)).frontCount(),
            fine.layout.knot_count);
  EXPECT_EQ(widest(coarse.problem), widest(fine.problem));
  EXPECT_LT(widest(fine.problem), fine.problem.variableCount() / 20);
  EXPECT_EQ(widest(chainProblem(12)), widest(chainProblem(48)));
}

TEST(StagedKkt, IsKeptForTheNextProblemOfTheSamePatternsOnly) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1)), twin = problemFrom(smallTrot(0.1)),
                        finer = problemFrom(smallTrot(0.05));
  const int n = pp.problem.variableCount();
  const std::vector<char> free(static_cast<std::size_t>(n), 0);
  std::vector<char> one_fixed = free;
  one_fixed[0] = 1;

  std::unique_ptr<StagedKkt> kkt = borrowStagedKkt(pp.problem, free);
  const StagedKkt* analysed = kkt.get();
  EXPECT_TRUE(kkt->madeFor(twin.problem, free));
  EXPECT_FALSE(kkt->madeFor(twin.problem, one_fixed));
  EXPECT_FALSE(kkt->madeFor(finer.problem, std::vector<char>(finer.problem.variableCount(), 0)));
  giveBackStagedKkt(std::move(kkt));
  kkt = borrowStagedKkt(twin.problem, free);
  EXPECT_EQ(kkt.get(), analysed);  // the same patterns: the same analysis

  // The kept one factors and solves as a new one does.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> h(static_cast<std::size_t>(pp.problem.hessianPattern().nonZeros())),
      j(static_cast<std::size_t>(pp.problem.jacobianPattern().nonZeros()));
  for (double& v : h) v = uniform(random);
  for (double& v : j) v = uniform(random);
  Eigen::VectorXd d(n), w(pp.problem.constraintCount()), b(n);
  for (int k = 0; k < n; ++k) d[k] = 5.0 + uniform(random), b[k] = uniform(random);
  for (int r = 0; r < w.size(); ++r) w[r] = std::pow(10.0, 3.0 * (uniform(random) + 1.0));
  StagedKkt fresh(twin.problem, free);
  ASSERT_TRUE(kkt->factor(h.data(), j.data(), d, w));
  ASSERT_TRUE(fresh.factor(h.data(), j.data(), d, w));
  Eigen::VectorXd x = b, y = b;
  kkt->solve(x);
  fresh.solve(y);
  EXPECT_EQ(x, y);

  giveBackStagedKkt(std::move(kkt));
  kkt = borrowStagedKkt(pp.problem, one_fixed);  // other fixed variables: analysed anew
  EXPECT_TRUE(kkt->madeFor(pp.problem, one_fixed));
  EXPECT_FALSE(kkt->madeFor(pp.problem, free));
  giveBackStagedKkt(std::move(kkt));
  kkt = borrowStagedKkt(finer.problem, std::vector<char>(finer.problem.variableCount(), 0));
  EXPECT_EQ(kkt->frontCount(), finer.layout.knot_count);
}

TEST(StagedKkt, IsKeptForEachOfTheShapesAReplannerTakesInTurn) {
  // A receding-horizon window alternates between shapes: each keeps its analysis.
  const PlanningProblem coarse = problemFrom(smallTrot(0.1)), finer = problemFrom(smallTrot(0.05));
  const std::vector<char> coarse_free(static_cast<std::size_t>(coarse.problem.variableCount()), 0),
      finer_free(static_cast<std::size_t>(finer.problem.variableCount()), 0);
  std::unique_ptr<StagedKkt> kkt = borrowStagedKkt(coarse.problem, coarse_free);
  const StagedKkt* coarse_analysis = kkt.get();
  giveBackStagedKkt(std::move(kkt));
  kkt = borrowStagedKkt(finer.problem, finer_free);
  const StagedKkt* finer_analysis = kkt.get();
  EXPECT_NE(finer_analysis, coarse_analysis);
  giveBackStagedKkt(std::move(kkt));
  for (int turn = 0; turn < 3; ++turn) {
    kkt = borrowStagedKkt(coarse.problem, coarse_free);
    EXPECT_EQ(kkt.get(), coarse_analysis);
    giveBackStagedKkt(std::move(kkt));
    kkt = borrowStagedKkt(finer.problem, finer_free);
    EXPECT_EQ(kkt.get(), finer_analysis);
    giveBackStagedKkt(std::move(kkt));
  }
}

// J v and Jᵀ v sum each row and column in a register over the lists of
// JacobianOrder; the terms come in the order of a scatter over the pattern
// (sorted by row, then column) into a zeroed vector, so the products are
// the scatter's to the bit, fixed columns left out of both.
TEST(JacobianOrder, ItsProductsAreTheScatterOverThePatternBitForBit) {
  const PlanningProblem pp = problemFrom(smallTrot(0.05));
  const Problem& problem = pp.problem;
  const int n = problem.variableCount(), m = problem.constraintCount();
  std::vector<char> fixed(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; j += 7) fixed[static_cast<std::size_t>(j)] = 1;
  const JacobianOrder order(problem.jacobianPattern(), m, n, fixed);
  Derivatives derivatives(problem, fixed);
  derivatives.useOrder(order);
  std::srand(41);
  for (double& v : derivatives.jacobian) v = std::rand() / static_cast<double>(RAND_MAX) - 0.5;
  derivatives.jacobianWritten();
  const Eigen::VectorXd u = Eigen::VectorXd::Random(n), y = Eigen::VectorXd::Random(m);
  Eigen::VectorXd ju(m), jty(n);
  derivatives.multiplyJacobian(u, ju);
  derivatives.multiplyJacobianTransposed(y, jty);
  const SparsityPattern& pattern = problem.jacobianPattern();
  Eigen::VectorXd scatter_ju = Eigen::VectorXd::Zero(m), scatter_jty = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < pattern.nonZeros(); ++k) {
    const int r = pattern.rows[k], c = pattern.cols[k];
    if (fixed[static_cast<std::size_t>(c)]) continue;
    scatter_ju[r] += derivatives.jacobian[k] * u[c];
    scatter_jty[c] += derivatives.jacobian[k] * y[r];
  }
  EXPECT_TRUE((ju.array() == scatter_ju.array()).all());
  EXPECT_TRUE((jty.array() == scatter_jty.array()).all());
  for (int j = 0; j < n; j += 7) EXPECT_EQ(jty[j], 0.0);
  EXPECT_GT(scatter_jty.cwiseAbs().maxCoeff(), 0.0);
}

TEST(StagedKkt, HoldsMemoryInProportionToItsStages) {
  const PlanningProblem coarse = problemFrom(smallTrot(0.1)), finer = problemFrom(smallTrot(0.05));
  const StagedKkt a(coarse.problem, std::vector<char>(static_cast<std::size_t>(coarse.problem.variableCount()), 0));
  const StagedKkt b(finer.problem, std::vector<char>(static_cast<std::size_t>(finer.problem.variableCount()), 0));
  // At least the fronts' values; twice the knots, about twice the bytes.
  EXPECT_GT(a.bytes(), sizeof(double) * static_cast<std::size_t>(coarse.problem.variableCount()));
  const double ratio = static_cast<double>(b.bytes()) / static_cast<double>(a.bytes());
  const double knots = static_cast<double>(finer.layout.knot_count) / coarse.layout.knot_count;
  EXPECT_GT(ratio, 0.7 * knots);
  EXPECT_LT(ratio, 1.3 * knots);
}

TEST(StagedKkt, APreparedAnalysisServesItsSolvesPastTheThreadsKeptOnes) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  const std::vector<char> free(static_cast<std::size_t>(pp.problem.variableCount()), 0);
  const IpmSolver solver;
  const std::unique_ptr<SolverWorkspace> workspace = solver.prepare(pp.problem);
  std::unique_ptr<StagedKkt> kept = borrowStagedKkt(pp.problem, free);
  const StagedKkt* kept_analysis = kept.get();
  giveBackStagedKkt(std::move(kept));
  const SolverOptions options = quietOptions(pp);
  StartPoint start;
  start.x = pp.problem.initialGuess();
  const SolverResult prepared = solver.solvePrepared(pp.problem, options, start, workspace.get());
  const SolverResult plain = solver.solveFrom(pp.problem, options, start);
  ASSERT_TRUE(prepared.converged());
  EXPECT_EQ(prepared.iterations, plain.iterations);
  EXPECT_EQ(prepared.x, plain.x);
  // The prepared solve took nothing from this thread's kept analyses.
  kept = borrowStagedKkt(pp.problem, free);
  EXPECT_EQ(kept.get(), kept_analysis);
  giveBackStagedKkt(std::move(kept));
}

TEST(StagedKkt, IsKeptPerThreadSoThatAnotherThreadsSolveLeavesIt) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1)), finer = problemFrom(smallTrot(0.05));
  const std::vector<char> free(static_cast<std::size_t>(pp.problem.variableCount()), 0);
  std::unique_ptr<StagedKkt> kkt = borrowStagedKkt(pp.problem, free);
  const StagedKkt* analysed = kkt.get();
  giveBackStagedKkt(std::move(kkt));

  // Another thread finds nothing kept for the same patterns, then solves a
  // Problem of other patterns and keeps that analysis.
  std::thread([&] {
    std::unique_ptr<StagedKkt> there = borrowStagedKkt(pp.problem, free);
    EXPECT_NE(there.get(), analysed);  // this thread's analysis is not lent to another
    giveBackStagedKkt(std::move(there));
    SolverOptions options = quietOptions(finer);
    options.max_iterations = 2;
    makeSolver("kleg-ipm")->solve(finer.problem, options);
  }).join();

  kkt = borrowStagedKkt(pp.problem, free);
  EXPECT_EQ(kkt.get(), analysed);  // nor evicted by it
  giveBackStagedKkt(std::move(kkt));
}

/// Three stages of two states and two legs of three forces each, and a
/// foothold held over all three. Per stage: a momentum row of all its eight
/// variables and the next stage's first state (kept as a slot by the split
/// fronts: eight entries or more), a friction row per leg (its three forces:
/// a block of the split fronts), a foothold row and a link to the next
/// stage's second state.
Problem handMadeProblem() {
  constexpr int kStages = 3, kPerStage = 8, n = kStages * kPerStage + 1, foothold = n - 1;
  RowWriter row;
  for (int i = 0; i < kStages; ++i) {
    const int first = kPerStage * i, next = first + kPerStage;
    std::vector<PolynomialRows::Term> momentum;
    for (int k = 0; k < kPerStage; ++k) momentum.push_back({0, first + k, 1.0 + 0.1 * k, 0.0});
    if (i + 1 < kStages) momentum.push_back({0, next, -1.0, 0.0});
    row(momentum, 0.0, 0.0);
    for (int leg = 0; leg < 2; ++leg) {
      const int f = first + 2 + 3 * leg;
      row({{0, f, 1.0, 0.0}, {0, f + 1, 0.5, 0.2}, {0, f + 2, -0.8, 0.0}}, -HUGE_VAL, 0.0);
    }
    row({{0, foothold, 1.0, 0.0}, {0, first + 1, -1.0, 0.1}}, -0.2, 0.2);
    if (i + 1 < kStages) row({{0, next + 1, 1.0, 0.0}, {0, first + 1, -1.0, 0.0}, {0, first, -0.1, 0.0}}, 0.0, 0.0);
  }
  StageMap map = StageMap::unknown(n, kStages);
  for (int j = 0; j < foothold; ++j) map.spans[j] = StageSpan{j / kPerStage, j / kPerStage};
  return polynomialProblem(row, map);
}

/// Random values of M's parts for `problem`, the row weights from 1 to 1e3.
struct NewtonValues {
  std::vector<double> hessian, jacobian;
  Eigen::VectorXd diagonal, weight, rhs;
};
NewtonValues randomNewtonValues(const Problem& problem, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const int n = problem.variableCount(), m = problem.constraintCount();
  NewtonValues v;
  v.hessian.resize(static_cast<std::size_t>(problem.hessianPattern().nonZeros()));
  v.jacobian.resize(static_cast<std::size_t>(problem.jacobianPattern().nonZeros()));
  for (double& h : v.hessian) h = uniform(random);
  for (double& j : v.jacobian) j = uniform(random);
  v.diagonal.resize(n), v.rhs.resize(n), v.weight.resize(m);
  for (int k = 0; k < n; ++k) v.diagonal[k] = 5.0 + uniform(random), v.rhs[k] = uniform(random);
  for (int r = 0; r < m; ++r) v.weight[r] = std::pow(10.0, 1.5 * (uniform(random) + 1.0));
  return v;
}

Eigen::MatrixXd denseCondensed(const Problem& problem, const NewtonValues& v) {
  return denseCondensed(problem, v.hessian, v.jacobian, v.diagonal, v.weight);
}

std::vector<char> noneFixed(const Problem& problem) {
  return std::vector<char>(static_cast<std::size_t>(problem.variableCount()), 0);
}

/// |x − x*| ≤ 1e-10 |x*| with x* from a dense LDLᵀ of M.
void expectDenseSolution(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd expected = M.ldlt().solve(b);
  EXPECT_LE((x - expected).norm(), 1e-10 * expected.norm());
}

TEST(CondensedFronts, FactorAndSolveAsADenseLdltOfTheSameMatrix) {
  const Problem problem = handMadeProblem();
  const FrontLayout layout = analyseStages(problem, noneFixed(problem));
  const NewtonValues v = randomNewtonValues(problem, 11);
  CondensedFronts fronts(layout);
  ASSERT_TRUE(fronts.factor(layout, v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  Eigen::VectorXd x = v.rhs;
  fronts.solve(layout, x);
  expectDenseSolution(denseCondensed(problem, v), v.rhs, x);
}

TEST(SplitFronts, FactorAndSolveAsADenseLdltOfTheSameMatrix) {
  const Problem problem = handMadeProblem();
  const FrontLayout layout = analyseStages(problem, noneFixed(problem));
  const NewtonValues v = randomNewtonValues(problem, 11);
  SplitFronts fronts(layout, HUGE_VAL);
  ASSERT_TRUE(fronts.factor(layout, v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  const Eigen::MatrixXd M = denseCondensed(problem, v);
  Eigen::VectorXd x = v.rhs;
  fronts.solve(layout, x, nullptr, nullptr);
  expectDenseSolution(M, v.rhs, x);

  // With the kept rows' c: M x = b + Jᵀ diag(w) c, and y = w (J x − c) on them.
  const int m = problem.constraintCount();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, problem.variableCount());
  for (int k = 0; k < problem.jacobianPattern().nonZeros(); ++k)
    J(problem.jacobianPattern().rows[k], problem.jacobianPattern().cols[k]) += v.jacobian[k];
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m), y = Eigen::VectorXd::Zero(m);
  int kept = 0;
  for (int r = 0; r < m; ++r)
    if (fronts.keepsRow(r)) c[r] = 0.5 - 0.1 * r, ++kept;
  EXPECT_EQ(kept, 3);  // the momentum rows
  x = v.rhs;
  fronts.solve(layout, x, &c, &y);
  expectDenseSolution(M, v.rhs + J.transpose() * v.weight.asDiagonal() * c, x);
  const Eigen::VectorXd expected_y = v.weight.asDiagonal() * (J * x - c);
  for (int r = 0; r < m; ++r)
    if (fronts.keepsRow(r)) {
      EXPECT_NEAR(y[r], expected_y[r], 1e-10 * expected_y.norm()) << "row " << r;
    }
}

TEST(StagedKkt, SplitAndCondensedFrontsGiveTheSameSolution) {
  const Problem problem = handMadeProblem();
  const NewtonValues v = randomNewtonValues(problem, 5);
  StagedKkt condensed(problem, noneFixed(problem), FrontForm::kCondensed),
      split(problem, noneFixed(problem), FrontForm::kSplit);
  ASSERT_TRUE(condensed.factor(v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  ASSERT_TRUE(split.factor(v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  EXPECT_FALSE(condensed.splitsFronts());
  EXPECT_TRUE(split.factoredSplit());
  Eigen::VectorXd x = v.rhs, z = v.rhs;
  condensed.solve(x);
  split.solve(z);
  EXPECT_LE((x - z).norm(), 1e-10 * x.norm());
}

TEST(StagedKkt, ANonPositiveDefiniteMatrixFailsToFactorInBothForms) {
  const Problem problem = handMadeProblem();
  const FrontLayout layout = analyseStages(problem, noneFixed(problem));
  NewtonValues v = randomNewtonValues(problem, 5);
  // M's diagonal entry of the second stage's first state negative: a pivot
  // of the split fronts' dense part, where the Schur complement is handed in.
  v.diagonal[8] = -1e7;
  ASSERT_LT(denseCondensed(problem, v)(8, 8), 0.0);
  CondensedFronts condensed(layout);
  SplitFronts split(layout, HUGE_VAL);
  EXPECT_FALSE(condensed.factor(layout, v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  EXPECT_FALSE(split.factor(layout, v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  // And every diagonal entry negative, the rows left out: the blocks of
  // the split fail first, and StagedKkt falls back to the condensed fronts.
  v.diagonal.setConstant(-50.0);
  v.weight.setZero();
  EXPECT_FALSE(condensed.factor(layout, v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  EXPECT_FALSE(split.factor(layout, v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  StagedKkt kkt(problem, noneFixed(problem), FrontForm::kSplit);
  EXPECT_FALSE(kkt.factor(v.hessian.data(), v.jacobian.data(), v.diagonal, v.weight));
  EXPECT_FALSE(kkt.factoredSplit());
}

TEST(StagedKkt, TheHandMadeProblemHasTheHandCountedFronts) {
  const Problem problem = handMadeProblem();
  const StagedKkt kkt(problem, noneFixed(problem));
  // Fronts 0 and 1: 8 pivots, handing on the next stage's two states and
  // the foothold; front 2: its 8 and the foothold, handing nothing on.
  EXPECT_EQ(kkt.frontCount(), 3);
  EXPECT_EQ(kkt.widestFront(), 11);
  EXPECT_EQ(kkt.couplingCount(), 1);
  const FrontLayout layout = analyseStages(problem, noneFixed(problem));
  ASSERT_EQ(layout.fronts.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(layout.fronts[s].pivots, s < 2 ? 8 : 9) << "front " << s;
    EXPECT_EQ(layout.fronts[s].handed, s < 2 ? 3 : 0) << "front " << s;
  }
  // The split is kept only within its budget of multiply-adds.
  const SplitFronts split(layout, HUGE_VAL);
  EXPECT_FALSE(split.empty());
  EXPECT_TRUE(SplitFronts(layout, split.operations()).empty());
}

TEST(IpmSolver, ReachesIpoptsOptimumWhereARowJoinsDistantStagesAndAVariableHasNone) {
  const Problem problem = chainProblem(12);
  SolverOptions options;
  options.verbose = false;
  const SolverResult result = makeSolver("kleg-ipm")->solve(problem, options);
  ASSERT_TRUE(result.converged()) << result.brief() << " | " << result.message;
  const double optimum = ipoptOptimum(problem, options);
  EXPECT_NEAR(result.objective, optimum, kRelativeObjective * std::abs(optimum));
}

/// A scenario file of examples/ or tests/corpus/, solved by kleg-ipm with
/// `overrides` (--set items) on top.
PlanningProblem ipmProblemOf(const std::string& file, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), "solver.name=kleg-ipm");
  return assemble(std::make_shared<Scenario>(loadScenarioFile(file, overrides)));
}

const std::string kFlight = std::string(KLEG_SOURCE_DIR) + "/tests/corpus/infeasible_flight.yaml";
/// The --set item of the tolerance floor.
std::string floorTolerance() {
  std::ostringstream item;
  item << "solver.tolerance=" << SolverOptions::kMinTolerance;
  return item.str();
}
const std::string kTolerance = floorTolerance();

TEST(IpmSolver, TheDefaultTrotAtTheToleranceFloorEndsConvergedOrAcceptable) {
  const PlanningProblem pp = ipmProblemOf(std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml", {kTolerance});
  const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, quietOptions(pp));
  EXPECT_TRUE(result.status == SolverStatus::kConverged || result.status == SolverStatus::kAcceptable)
      << result.brief() << " | " << result.message;
  EXPECT_LE(result.max_violation, SolverOptions::kMinTolerance) << result.brief();
}

TEST(IpmSolver, AStallWithTheRowsMetToRoundingEndsAcceptable) {
  // At the floor, the line search of these fails at a violation of 1e-13
  // (before the rule: `error` after restoration found nothing to reduce).
  for (const char* example : {"gap_wide.yaml", "gap_bound.yaml"}) {
    SCOPED_TRACE(example);
    const PlanningProblem pp = ipmProblemOf(std::string(KLEG_EXAMPLES_DIR) + "/" + example, {kTolerance});
    const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, quietOptions(pp));
    EXPECT_EQ(result.status, SolverStatus::kAcceptable) << result.brief() << " | " << result.message;
    EXPECT_NE(result.message.find("rows met to rounding"), std::string::npos) << result.message;
    EXPECT_LE(result.max_violation, SolverOptions::kMinTolerance) << result.brief();
    EXPECT_TRUE(result.usable());
  }
}

TEST(IpmSolver, TheInfeasibleFlightStillEndsInfeasible) {
  for (const std::string& tolerance : {std::string("solver.tolerance=1e-6"), kTolerance}) {
    SCOPED_TRACE(tolerance);
    const PlanningProblem pp = ipmProblemOf(kFlight, {tolerance});
    const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, quietOptions(pp));
    EXPECT_EQ(result.status, SolverStatus::kInfeasible) << result.brief() << " | " << result.message;
    EXPECT_GT(result.max_violation, 1e-3);
  }
}

TEST(IpmSolver, AnIterationLimitOnTheInfeasibleFlightIsReportedAsSuch) {
  const PlanningProblem pp = ipmProblemOf(kFlight);
  for (const int limit : {1, 3, 10}) {
    SCOPED_TRACE("max_iterations " + std::to_string(limit));
    SolverOptions options = quietOptions(pp);
    options.max_iterations = limit;
    const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, options);
    EXPECT_EQ(result.status, SolverStatus::kMaxIterations) << result.brief() << " | " << result.message;
    EXPECT_EQ(result.iterations, limit) << result.brief();
    EXPECT_TRUE(result.usable());
  }
}

/// The iterations of a verbose solve's log that restoration took: their
/// progress lines give no optimality ("-").
std::vector<int> restorationIterations(const std::string& log) {
  std::vector<int> found;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    int iteration = 0;
    std::string objective, violation, optimality;
    if (fields >> iteration >> objective >> violation >> optimality && optimality == "-") found.push_back(iteration);
  }
  return found;
}

TEST(IpmSolver, EveryRestorationIterationCountsAgainstTheLimit) {
  // A longer flight, farther to go: its solve enters restoration three
  // times, for several iterations each.
  const PlanningProblem pp = ipmProblemOf(kFlight, {"gait.phases.1.duration=1.5", "task.goal=[4.0, 0.0]"});
  std::ostringstream log;
  SolverOptions options = quietOptions(pp);
  options.verbose = true;
  options.log = &log;
  const SolverResult full = makeSolver("kleg-ipm")->solve(pp.problem, options);
  const std::vector<int> restoration = restorationIterations(log.str());
  ASSERT_GE(restoration.size(), 3u) << "the solve no longer goes through restoration:\n" << log.str();
  for (const int limit : restoration) {
    SCOPED_TRACE("max_iterations " + std::to_string(limit) + ", inside restoration");
    ASSERT_LE(limit, full.iterations);  // the last may be restoration's, which found the rows cannot be met
    options = quietOptions(pp);
    options.max_iterations = limit;
    const SolverResult result = makeSolver("kleg-ipm")->solve(pp.problem, options);
    EXPECT_EQ(result.status, SolverStatus::kMaxIterations) << result.brief() << " | " << result.message;
    EXPECT_EQ(result.iterations, limit) << result.brief();
    EXPECT_TRUE(result.usable());
  }
}

}  // namespace
}  // namespace kleg::test
