/// The steps of kleg-ipm on small hand-made problems, each of which needs
/// one part of the method: the second-order correction (the Maratos effect
/// on a circle), feasibility restoration, entered where the line search fails and left
/// once the filter takes the point (and Wächter and Biegler's example), and
/// Mehrotra's predictor–corrector (σ from the affine-scaling step, μ from
/// σ, and the plain step while the rows are far from met), Gondzio's
/// centrality correctors on a cut step and none on a whole one. The method's
/// IterationTrace shows what each iteration did.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/nlp/quadratic_cost.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/iteration_trace.h"
#include "support/boxed_variables.h"
#include "support/polynomial_rows.h"
#include "support/traced_ipm.h"

namespace kleg::test {
namespace {

using Term = PolynomialRows::Term;

/// The problem ½ w Σ (x_j − t_j)² over `rows`, x starting at `start` within
/// [lower, upper].
Problem handMade(const RowWriter& rows, double weight, const std::vector<double>& targets,
                 const std::vector<double>& start, const std::vector<double>& lower,
                 const std::vector<double>& upper) {
  const int n = static_cast<int>(targets.size());
  VariableBlock x = boxedVariables("x", n);
  for (int j = 0; j < n; ++j) x.initial[j] = start[j], x.lower[j] = lower[j], x.upper[j] = upper[j];
  std::vector<std::unique_ptr<ConstraintBlock>> blocks;
  if (!rows.bounds.empty()) blocks.push_back(std::make_unique<PolynomialRows>(rows.terms, rows.bounds));
  QuadraticCost cost{"pull", CostTerm::kOther, weight, {}, {}};
  cost.addTracking(0, targets.data(), n);
  return Problem({x}, std::move(blocks), {cost});
}

using Solved = TracedSolve;

Solved solve(const Problem& problem, const IpmOptions& ipm = {}, double tolerance = 1e-8) {
  return solveTraced(problem, ipm, tolerance);
}

int count(const IterationTrace& trace, bool IterationRecord::*flag) {
  int n = 0;
  for (const IterationRecord& r : trace) n += r.*flag ? 1 : 0;
  return n;
}

// ---------------------------------------------------------------------------
// Second-order correction
// ---------------------------------------------------------------------------

/// min 2(x₁² + x₂² − 1) − x₁ on the circle x₁² + x₂² = 1, from a point on
/// it: the full Newton step raises both θ and f, so the filter rejects it
/// however close the start is (the Maratos effect), unless the step is
/// corrected for the circle's curvature. The optimum is (1, 0).
Problem maratos(double angle) {
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, 0.0, 1.0}}, 1.0, 1.0);
  // 2(x₁² + x₂²) − x₁ = ½ · 4 · ((x₁ − ¼)² + x₂²) − ⅛
  return handMade(rows, 4.0, {0.25, 0.0}, {std::cos(angle), std::sin(angle)}, {-10.0, -10.0},
                  {10.0, 10.0});
}

TEST(IpmSecondOrderCorrection, TakesTheFullStepOnTheCircleThatTheFilterRejectsUncorrected) {
  const Solved run = solve(maratos(0.6));
  ASSERT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  EXPECT_NEAR(run.end.x[0], 1.0, 1e-7);
  EXPECT_NEAR(run.end.x[1], 0.0, 1e-7);
  EXPECT_GE(count(run.trace, &IterationRecord::second_order_correction), 1);
  for (const IterationRecord& r : run.trace) {
    if (r.second_order_correction) {
      EXPECT_GT(r.alpha, 0.9) << "a corrected step is the whole step";
    }
  }
}

TEST(IpmSecondOrderCorrection, WithoutItTheSameStartTakesShortSteps) {
  IpmOptions none;
  none.max_soc = 0;
  const Solved corrected = solve(maratos(0.6)), plain = solve(maratos(0.6), none);
  ASSERT_EQ(plain.end.status, SolverStatus::kConverged) << plain.end.message;
  EXPECT_EQ(count(plain.trace, &IterationRecord::second_order_correction), 0);
  int short_steps = 0;
  for (const IterationRecord& r : plain.trace) short_steps += r.alpha < 0.9 ? 1 : 0;
  EXPECT_GE(short_steps, 1);
  EXPECT_LT(corrected.end.iterations, plain.end.iterations);
}

// ---------------------------------------------------------------------------
// Feasibility restoration
// ---------------------------------------------------------------------------

/// Wächter and Biegler (2000): min x₁ subject to x₁² − x₂ = 1, x₁ − x₃ = ½,
/// x₂, x₃ ≥ 0, from (−2, 1, 1). The steps of a barrier method keeping x₂
/// and x₃ inside their bounds shrink to nothing at an infeasible point; a
/// method that minimizes the violation (restoration) leaves it and reaches
/// the optimum (1, 0, ½) (kleg-ipm's first steps do not get stuck at all:
/// its start moves x₂, x₃ inside their bounds first). Here the objective is ½ · 0.1 (x₁ + 10)², which,
/// too, only ever pulls x₁ down, in x₁ ∈ [−10, 10] and x₂, x₃ ∈ [0, 100]
/// (upper bounds far off).
Problem waechterBiegler() {
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, -1.0, 0.0}}, 1.0, 1.0);
  rows({{0, 0, 1.0, 0.0}, {0, 2, -1.0, 0.0}}, 0.5, 0.5);
  return handMade(rows, 0.1, {-10.0, 0.0, 0.0}, {-2.0, 1.0, 1.0}, {-10.0, 0.0, 0.0}, {10.0, 100.0, 100.0});
}

TEST(IpmRestoration, WaechterAndBieglersStartReachesTheOptimum) {
  const Solved run = solve(waechterBiegler());
  ASSERT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  EXPECT_NEAR(run.end.x[0], 1.0, 1e-6);
  EXPECT_NEAR(run.end.x[1], 0.0, 1e-6);
  EXPECT_NEAR(run.end.x[2], 0.5, 1e-6);
}

/// ½ ((x₁ − 3)² + (x₂ − 4)²) on the circle x₁² + x₂² = 100, from (½, ½),
/// θ₀ = 99.5, with θ_max = theta_max_fact θ₀. The Newton step overshoots
/// to about (50, 50); along it no trial point the line search tries has θ
/// within θ_max = θ₀ / 100, so it fails and restoration's Gauss–Newton
/// steps take θ down until the filter takes the point, then the method
/// goes on to the optimum (6, 8).
Problem farCircle() {
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, 0.0, 1.0}}, 100.0, 100.0);
  return handMade(rows, 1.0, {3.0, 4.0}, {0.5, 0.5}, {0.0, 0.0}, {200.0, 200.0});
}

/// The solve of `problem` with θ_max = θ₀ / 100, so that its first line
/// search fails, expected to converge at `optimum`.
Solved solveThroughRestoration(const Problem& problem, const std::vector<double>& optimum) {
  IpmOptions ipm;
  ipm.theta_max_fact = 1e-2;
  Solved run = solve(problem, ipm);
  EXPECT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  for (std::size_t j = 0; j < optimum.size(); ++j) EXPECT_NEAR(run.end.x[static_cast<Eigen::Index>(j)], optimum[j], 1e-6);
  return run;
}

TEST(IpmRestoration, IsEnteredWhereTheLineSearchFailsAndLeftOnceTheFilterTakesThePoint) {
  const Solved run = solveThroughRestoration(farCircle(), {6.0, 8.0});
  ASSERT_GE(count(run.trace, &IterationRecord::restoration), 1) << "restoration was entered";
  EXPECT_TRUE(run.trace.front().restoration) << "the first line search fails";
  // Left once the point is within θ_max (1 % of θ₀ = 99.5): the iterations
  // after the last of restoration are the method's own.
  std::size_t last = 0;
  for (std::size_t k = 0; k < run.trace.size(); ++k)
    if (run.trace[k].restoration) last = k;
  ASSERT_LT(last + 1, run.trace.size());
  EXPECT_FALSE(run.trace[last + 1].restoration);
  EXPECT_LE(run.trace[last].theta, 0.995);
  for (std::size_t k = 0; k < last; ++k) {
    if (run.trace[k].restoration) {
      EXPECT_GT(run.trace[k].theta, 0.995) << "left at the first point within θ_max";
    }
  }
  // Each restoration step reduced the violation.
  for (std::size_t k = 1; k < run.trace.size(); ++k) {
    if (run.trace[k].restoration && run.trace[k - 1].restoration) {
      EXPECT_LT(run.trace[k].theta, run.trace[k - 1].theta);
    }
  }
  // With the default θ_max the same start needs no restoration.
  EXPECT_EQ(count(solve(farCircle()).trace, &IterationRecord::restoration), 0);
}

TEST(IpmRestoration, AnInfeasibleProblemEndsInRestorationAsInfeasible) {
  // x₁² + x₂² = −1 has no point: restoration reduces θ to its least and stops.
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, 0.0, 1.0}}, -1.0, -1.0);
  const Solved run = solve(handMade(rows, 1.0, {0.5, 0.5}, {1.0, 1.0}, {-10.0, -10.0}, {10.0, 10.0}));
  EXPECT_EQ(run.end.status, SolverStatus::kInfeasible) << run.end.message;
  EXPECT_GE(count(run.trace, &IterationRecord::restoration), 1);
  EXPECT_NEAR(run.end.x[0], 0.0, 1e-3);
  EXPECT_NEAR(run.end.x[1], 0.0, 1e-3);
}

/// ½ (x₁² + x₂²) on the parabola x₂ = x₁² with x₁ + x₂ ≥ 2 (an equality and
/// an inequality row), from (3, −2): both rows violated, θ₀ = 12. With
/// θ_max = θ₀ / 100 the first line search fails, and restoration, an
/// interior point solve on the elastic rows c − p + n = 0, hands back a
/// point the filter takes; the method then reaches the optimum (1, 1).
Problem parabolaAboveALine() {
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, -1.0, 0.0}}, 0.0, 0.0);
  rows({{0, 0, 1.0, 0.0}, {0, 1, 1.0, 0.0}}, 2.0, std::numeric_limits<double>::infinity());
  return handMade(rows, 1.0, {0.0, 0.0}, {3.0, -2.0}, {-10.0, -10.0}, {10.0, 10.0});
}

TEST(IpmRestoration, FromAnInfeasibleStartTheElasticProblemReachesAPointTheFilterTakes) {
  const Solved run = solveThroughRestoration(parabolaAboveALine(), {1.0, 1.0});
  ASSERT_FALSE(run.trace.empty());
  EXPECT_TRUE(run.trace.front().restoration) << "the first line search fails";
  // One restoration, left at the first point within θ_max = 0.12 with θ
  // below 0.9 θ₀; the method's own iterations follow.
  std::size_t restoration = 0;
  while (restoration < run.trace.size() && run.trace[restoration].restoration) ++restoration;
  ASSERT_LT(restoration, run.trace.size());
  EXPECT_LE(run.trace[restoration - 1].theta, 0.12);
  for (std::size_t k = 0; k + 1 < restoration; ++k) EXPECT_GT(run.trace[k].theta, 0.12) << "restoration step " << k;
  EXPECT_EQ(count(run.trace, &IterationRecord::restoration), static_cast<int>(restoration));
  // The same start with the default θ_max needs none.
  EXPECT_EQ(count(solve(parabolaAboveALine()).trace, &IterationRecord::restoration), 0);
}

// ---------------------------------------------------------------------------
// Mehrotra's predictor–corrector
// ---------------------------------------------------------------------------

/// ½ Σ (x_j − t_j)² in the box [0, 1]⁴ with two targets outside it: two
/// bounds are active at the optimum (0, 0.3, 0.8, 1).
Problem boxedQuadratic() {
  return handMade(RowWriter{}, 1.0, {-0.5, 0.3, 0.8, 1.7}, {0.5, 0.5, 0.5, 0.5}, {0, 0, 0, 0}, {1, 1, 1, 1});
}

TEST(IpmMehrotra, TheCenteringIsTheAffineStepsComplementarityCubedAndSetsMu) {
  const double tolerance = 1e-8;
  const Solved run = solve(boxedQuadratic(), {}, tolerance);
  ASSERT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  EXPECT_NEAR(run.end.x[0], 0.0, 1e-7);
  EXPECT_NEAR(run.end.x[3], 1.0, 1e-7);
  const IpmOptions ipm;
  const double mu_min = ipm.mu_min_fact * tolerance;
  int predicted = 0;
  for (const IterationRecord& r : run.trace) {
    if (r.restoration || std::isnan(r.sigma)) continue;
    ++predicted;
    // The affine-scaling step lowers the mean complementarity: σ < 1.
    EXPECT_LT(r.mean_affine, r.mean_complementarity) << "iteration " << r.iteration;
    EXPECT_NEAR(r.sigma, std::pow(r.mean_affine / r.mean_complementarity, ipm.predictor_sigma_power),
                1e-12 * std::max(1.0, r.sigma));
    EXPECT_DOUBLE_EQ(r.mu, std::max(mu_min, std::min(r.mu_before, r.sigma * r.mean_complementarity)))
        << "iteration " << r.iteration;
  }
  EXPECT_EQ(predicted, static_cast<int>(run.trace.size())) << "a problem of bounds alone is always feasible";
  // σ μ̄ falls faster than the monotone rule's factor κ_μ at least once.
  bool faster = false;
  for (const IterationRecord& r : run.trace) faster |= r.mu < ipm.mu_linear_decrease_factor * r.mu_before;
  EXPECT_TRUE(faster);
}

TEST(IpmMehrotra, FarFromTheRowsItTakesThePlainStepAndLeavesMu) {
  // x₁ + x₂ = 10 from x = 0: the violation 10 is far above 30 μ̄.
  RowWriter rows;
  rows({{0, 0, 1.0, 0.0}, {0, 1, 1.0, 0.0}}, 10.0, 10.0);
  const Solved run = solve(handMade(rows, 1.0, {3.0, 4.0}, {0.1, 0.1}, {0.0, 0.0}, {20.0, 20.0}));
  ASSERT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  EXPECT_NEAR(run.end.x[0], 4.5, 1e-6);
  EXPECT_NEAR(run.end.x[1], 5.5, 1e-6);
  ASSERT_FALSE(run.trace.empty());
  const IterationRecord& first = run.trace.front();
  EXPECT_TRUE(std::isnan(first.sigma));
  EXPECT_TRUE(std::isnan(first.mean_affine));
  EXPECT_EQ(first.mu, first.mu_before);
  // Once the row is met, the predictor takes over.
  EXPECT_FALSE(std::isnan(run.trace.back().sigma));
}

// ---------------------------------------------------------------------------
// Gondzio's centrality correctors
// ---------------------------------------------------------------------------

IpmOptions withCorrectors(int k) {
  IpmOptions ipm;
  ipm.max_centrality_correctors = k;
  return ipm;
}

/// The smaller of the step's two fractions to the boundary, as the trace records them.
double smallerFraction(const IterationRecord& r) { return std::min(r.alpha_max, r.alpha_dual); }

TEST(IpmCentralityCorrectors, ACutStepIsLengthenedByWhatTheCorrectorPromised) {
  // The box's targets outside it cut the first steps; until the first
  // corrector is kept, both solves are the same, and at that iteration the
  // kept step goes at least γ of the way to its trial step farther.
  const IpmOptions ipm = withCorrectors(1);
  const Solved plain = solve(boxedQuadratic(), withCorrectors(0)), corrected = solve(boxedQuadratic(), ipm);
  ASSERT_EQ(plain.end.status, SolverStatus::kConverged) << plain.end.message;
  ASSERT_EQ(corrected.end.status, SolverStatus::kConverged) << corrected.end.message;
  for (const IterationRecord& r : plain.trace) EXPECT_EQ(r.centrality_correctors, 0);
  std::size_t first = 0;
  while (first < corrected.trace.size() && corrected.trace[first].centrality_correctors == 0) ++first;
  ASSERT_LT(first, corrected.trace.size()) << "no corrector was kept";
  ASSERT_LT(first, plain.trace.size());
  for (std::size_t k = 0; k < first; ++k) {
    EXPECT_EQ(corrected.trace[k].alpha, plain.trace[k].alpha) << "iteration " << k;
    EXPECT_EQ(corrected.trace[k].mu, plain.trace[k].mu) << "iteration " << k;
  }
  const double before = smallerFraction(plain.trace[first]), after = smallerFraction(corrected.trace[first]);
  ASSERT_LT(before, 1.0);
  const double asked = std::min(1.0, before + ipm.centrality_step_increase) - before;
  EXPECT_GE(after, before + ipm.centrality_acceptance * asked) << "iteration " << first;
  EXPECT_LE(corrected.trace[first].centrality_correctors, ipm.max_centrality_correctors);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(corrected.end.x[j], plain.end.x[j], 1e-7) << "x" << j;
}

TEST(IpmCentralityCorrectors, StepsTakenWholeTryNoneAndStayTheSame) {
  // ½ |x − t|² with t inside a wide box: every step is taken whole, so
  // the correctors leave every iterate as it was, to the bit.
  const Problem problem = handMade(RowWriter{}, 1.0, {0.3, -0.2, 0.7}, {0.0, 0.0, 0.0}, {-10, -10, -10}, {10, 10, 10});
  const Solved plain = solve(problem, withCorrectors(0)), corrected = solve(problem, withCorrectors(3));
  ASSERT_EQ(corrected.end.status, SolverStatus::kConverged) << corrected.end.message;
  ASSERT_EQ(corrected.trace.size(), plain.trace.size());
  for (std::size_t k = 0; k < plain.trace.size(); ++k) {
    const IterationRecord &a = plain.trace[k], &b = corrected.trace[k];
    EXPECT_EQ(a.alpha_max, 1.0) << "iteration " << k;
    EXPECT_EQ(a.alpha_dual, 1.0) << "iteration " << k;
    EXPECT_EQ(b.centrality_correctors, 0) << "iteration " << k;
    EXPECT_EQ(b.mu, a.mu);
    EXPECT_EQ(b.theta, a.theta);
  }
  for (int j = 0; j < 3; ++j) EXPECT_EQ(corrected.end.x[j], plain.end.x[j]) << "x" << j;
}

// ---------------------------------------------------------------------------
// The regularization and the fraction to the boundary in the trace
// ---------------------------------------------------------------------------

TEST(IpmTrace, AConvexProblemNeedsNoRegularizationAndItsStepsStayWithinTheBounds) {
  const Solved run = solve(boxedQuadratic());
  ASSERT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  bool cut = false;
  for (const IterationRecord& r : run.trace) {
    EXPECT_EQ(r.hessian_perturbation, 0.0) << "iteration " << r.iteration;
    ASSERT_FALSE(std::isnan(r.alpha_max)) << "iteration " << r.iteration;
    EXPECT_GT(r.alpha_max, 0.0);
    EXPECT_LE(r.alpha_max, 1.0);
    EXPECT_LE(r.alpha, r.alpha_max) << "iteration " << r.iteration;
    cut |= r.alpha_max < 1.0;
  }
  // The targets −0.5 and 1.7 lie outside the box: the first Newton step leaves it.
  EXPECT_TRUE(cut);
}

TEST(IpmTrace, TheFarSideOfACircleNeedsTheHessianPerturbed) {
  // ½ |x − (−0.5, 0)|² on the circle x₁² + x₂² = 1, from near (1, 0), the
  // point farthest from the target: there the Lagrangian's curvature along
  // the circle is 1 + 2y with y = −0.75, negative, until the iterate has
  // gone round to the optimum (−1, 0), where it is 1 + 2 · (−0.25) > 0.
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, 0.0, 1.0}}, 1.0, 1.0);
  const Solved run = solve(handMade(rows, 1.0, {-0.5, 0.0}, {std::cos(0.3), std::sin(0.3)}, {-10.0, -10.0},
                                    {10.0, 10.0}));
  ASSERT_EQ(run.end.status, SolverStatus::kConverged) << run.end.message;
  EXPECT_NEAR(run.end.x[0], -1.0, 1e-6);
  EXPECT_NEAR(run.end.x[1], 0.0, 1e-6);
  ASSERT_FALSE(run.trace.empty());
  EXPECT_EQ(run.trace.front().hessian_perturbation, 0.0) << "y = 0 at the start: the Hessian is the cost's";
  double largest = 0.0;
  for (const IterationRecord& r : run.trace) largest = std::max(largest, r.hessian_perturbation);
  EXPECT_GT(largest, 0.0);
  EXPECT_EQ(run.trace.back().hessian_perturbation, 0.0) << "convex near the optimum";
}

TEST(IpmTrace, ThePerturbationLeavesTheVariablesOfDiagonallyDominantRowsAlone) {
  // The far side of the circle in x₀, x₁ as above, started with its row's
  // multiplier y = −0.75, so that the first Newton matrix is indefinite in
  // x₀ and x₁; x₂ is pulled to 1 by a cost of its own and is in no row.
  // Its row of H + Σ is dominant: the first step takes it to 1 (but for
  // its bounds' barrier), where δ on every variable would give it
  // 1 / (1 + δ) with δ ≥ 0.5, the most x₀ and x₁ lack (1 + 2y = −0.5).
  RowWriter rows;
  rows({{0, 0, 0.0, 1.0}, {0, 1, 0.0, 1.0}}, 1.0, 1.0);
  Problem problem = handMade(rows, 1.0, {-0.5, 0.0, 1.0}, {std::cos(0.3), std::sin(0.3), 0.0}, {-10.0, -10.0, -10.0},
                             {10.0, 10.0, 10.0});
  problem.setInitialMultipliers(Eigen::VectorXd::Constant(1, -0.75));
  const Solved run = solveTraced(problem, {}, 1e-8, /*max_iterations=*/1);
  const IterationTrace& trace = run.trace;
  const BackendEnd& end = run.end;
  ASSERT_EQ(trace.size(), 1u);
  EXPECT_GE(trace[0].hessian_perturbation, 0.5) << "the first matrix is indefinite";
  EXPECT_EQ(trace[0].alpha, 1.0);
  EXPECT_NEAR(end.x[2], 1.0, 1e-6);
}

}  // namespace
}  // namespace kleg::test
