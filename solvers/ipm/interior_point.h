#pragma once
/// The interior point method of kleg-ipm on one Problem: the iterate, its
/// derivatives and the method's workspace, all sized when it is made, and
/// run() for the iterations (docs/solvers.md). The adapter, IpmSolver,
/// wraps it in the common result record.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/ipm/bounds.h"
#include "kleg/solvers/ipm/centrality_correctors.h"
#include "kleg/solvers/ipm/derivatives.h"
#include "kleg/solvers/ipm/filter.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/ipm_solver.h"
#include "kleg/solvers/ipm/iterate.h"
#include "kleg/solvers/ipm/iteration_trace.h"
#include "kleg/solvers/ipm/newton_system.h"
#include "kleg/solvers/ipm/restoration.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {

/// One solve of the method; run() once.
class InteriorPoint {
 public:
  /// `prepared`, when given, is the analysis of the Problem's fronts a
  /// caller keeps (IpmSolver::prepare), used if it fits.
  InteriorPoint(const Problem& problem, const SolverOptions& options, const IpmOptions& ipm, ProgressPrinter& progress,
                Stopwatch& stopwatch, EvaluationFailure& failure, StagedKkt* prepared = nullptr);
  InteriorPoint(const InteriorPoint&) = delete;
  InteriorPoint& operator=(const InteriorPoint&) = delete;

  /// Runs the method from `start` (or the Problem's initial guess).
  BackendEnd run(const StartPoint* start, StartPoint* end);
  /// Appends a record of each iteration run() takes to `trace` (none: the
  /// default, and then nothing is recorded).
  void keepTrace(IterationTrace* trace) { trace_ = trace; }
  /// The factorizations and solves run() has made so far.
  const LinearAlgebraCount& linearAlgebra() const { return newton_.count(); }

 private:
  // Restoration is a solve of its own on the method's parts (restoration.h).
  friend class RestorationPhase;

  // Evaluations, each recorded; false stops the solve.
  template <typename Evaluate>
  bool evaluate(Evaluate&& evaluation) {
    return failure_.record(stopwatch_.time(evaluation));
  }
  bool evaluatePoint(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& g) {
    return evaluate([&] { return problem_.objective(x.data(), &f); }) &&
           evaluate([&] { return problem_.constraints(x.data(), g.data()); });
  }
  bool evaluateDerivatives() {
    return evaluate([&] { return problem_.objectiveGradient(point_.x.data(), derivatives_.gradient.data()); }) &&
           evaluate([&] { return derivatives_.evaluateJacobian(problem_, point_.x.data()); });
  }

  /// x inside its bounds, y and z_L, z_U from `start` or the central path.
  void initialize(const StartPoint* start);
  /// s inside its bounds at g(x), v_L and v_U on the central path or from
  /// the row multipliers y that initialize() took.
  void initializeSlacks();
  double pushInside(double v, double lo, double hi) const;
  /// c(x, s): g − bound on equality rows, g − s on inequality rows.
  double residual(int r, const Eigen::VectorXd& g, const Eigen::VectorXd& s) const {
    switch (kind_[r]) {
      case RowKind::kEquality: return g[r] - gl_[r];
      case RowKind::kInequality: return g[r] - s[r];
      default: return 0.0;
    }
  }
  /// How far (g, s) is from the rows: the 1-norm θ of the residuals and
  /// the largest of them; the residuals go to `c`.
  Feasibility feasibility(const Eigen::VectorXd& g, const Eigen::VectorXd& s, Eigen::VectorXd& c) const;
  /// Σ log of the gaps to the bounds at (x, s): the barrier objective is
  /// φ = f − μ Σ log.
  double logBarrier(const Eigen::VectorXd& x, const Eigen::VectorXd& s) const;

  struct Errors {
    double dual = 0.0, primal = 0.0, complementarity = 0.0, scaled = 0.0;
    double mean_product = 0.0;  ///< the mean complementarity product, μ̄
  };
  Errors optimalityError(double mu) const;
  /// The errors for the barriers μ₀ and μ₁ in one pass over the iterate.
  void optimalityErrors(double mu0, double mu1, Errors (&e)[2]) const;

  /// The step for the barrier μ from the last factorization, the rows'
  /// residuals taken from `c` (c(x, s) itself, or the second-order
  /// corrected one).
  void computeStep(const Eigen::VectorXd& c, bool refine = true) {
    newton_.computeStep(point_, {mu_, c, *cross_in_use_, nullptr, refine}, step_);
  }
  /// The mean complementarity product over the bounds after the primal
  /// step α_p and the dual step α_d (both 0: at the iterate).
  double meanComplementarity(double alpha_p, double alpha_d) const;
  /// Mehrotra's predictor–corrector: the affine-scaling step (μ = 0) of the
  /// current factorization gives σ = (μ̄_aff / μ̄)³ and μ ← max(μ_min,
  /// min(μ, σ μ̄)); the step is then recomputed for the new μ with the
  /// predictor's second-order terms taken off the complementarity, and
  /// improved by centrality correctors (centrality_correctors.h). Far
  /// from feasible (largest violation above κ μ̄) it leaves μ and computes
  /// the plain step. `error`: the iterate's errors.
  void adaptBarrier(double mu_min, const Errors& error);
  /// The least barrier, μ_min = mu_min_fact × tolerance.
  double muMin() const { return options_.tolerance * ipm_.mu_min_fact; }
  /// μ ← mu, with the fraction to the boundary τ = max(τ_min, 1 − μ) and the
  /// filter reset for the new barrier problem.
  void lowerBarrier(double mu) {
    mu_ = mu;
    tau_ = std::max(ipm_.tau_min, 1.0 - mu_);
    filter_.clear();
  }
  double fractionToBoundary(double tau) const;
  double dualFractionToBoundary(double tau) const;
  void trialPoint(double alpha, const Eigen::VectorXd& dx, const Eigen::VectorXd& ds);
  /// Where the line search starts: θ₀, φ₀ and the slope ∇φᵀd along the step.
  struct SearchStart {
    double theta = 0.0, phi = 0.0, slope = 0.0;
  };
  /// A trial point's feasibility and barrier objective φ = f − μ Σ log.
  struct TrialValues {
    Feasibility feasibility;
    double log_barrier = 0.0, phi = 0.0;
  };
  /// ∇φᵀd and, in the same pass, the fraction to the boundary α_max.
  void slopeAndFraction(double& slope, double& alpha_max) const;
  /// The trial point by the step α, evaluated; false at a failed evaluation.
  bool evaluateTrial(double alpha, TrialValues& values);
  /// The filter takes the trial at the step α: with the switching condition
  /// (f_type) by Armijo on φ, else by sufficient decrease of θ or φ.
  bool acceptable(const SearchStart& from, double alpha, const TrialValues& trial, bool& f_type) const;
  /// Moves to the trial point the line search accepted, reached by the step
  /// α; a step not of f-type first adds the margin of (θ₀, φ₀) to the
  /// filter. Returns α.
  double acceptLineSearchTrial(double alpha, const TrialValues& trial, bool f_type, const SearchStart& from);
  enum class Correction { kAccepted, kRejected, kFailed };
  /// Second-order corrections of the full step α that raised θ to theta_t
  /// (at most max_soc, while θ falls by kappa_soc); the step is restored
  /// when none is accepted.
  Correction correct(const SearchStart& from, double alpha, double theta_t, double& alpha_taken);
  /// Backtracking filter line search; false when the step fell below α_min.
  bool lineSearch(double& alpha_taken);
  /// The rows' scale: the largest |g_r| at the iterate or finite bound of a
  /// row, and at least 1.
  double rowScale() const;
  /// The iterate's largest row residual is within kRoundingEpsilons machine
  /// epsilons of the rows' scale: rounding, not infeasibility.
  bool feasibleToRounding() const;
  /// The end of the solve with `status`, the iterate stored in end_.
  BackendEnd finish(SolverStatus status, std::string message) const;
  BackendEnd failedEvaluation() const;
  /// A stall with the rows met to rounding: `acceptable` once the scaled
  /// optimality error at the iterate is within acceptable_tol.
  BackendEnd finishStalled(const char* why);
  /// Converged, or at the iteration or time limit: the end; else none.
  std::optional<BackendEnd> stoppingTest(const Errors& error) const;
  /// Monotone barrier update (Fiacco–McCormick) while the barrier problem's
  /// error is within κ_ε μ; adaptBarrier() may lower μ further.
  void updateBarrier(double mu_min, double barrier_error);
  /// Every |Δx_j| within tiny_step_tol (1 + |x_j|): too small for a line search.
  bool tinyStep() const;
  /// Moves by the whole step; false at a failed evaluation.
  bool takeFullStep();
  /// After a failed line search: restoration, and the end it may bring
  /// (none when it restored the iterate).
  std::optional<BackendEnd> recover();
  /// Moves to the trial point by the step α, `trial` its feasibility.
  void acceptTrial(double alpha, const Feasibility& trial);
  void record(const IterationRecord& r) {
    if (trace_) trace_->push_back(r);
  }

  const Problem& problem_;
  const SolverOptions& options_;
  const IpmOptions& ipm_;
  ProgressPrinter& progress_;
  Stopwatch& stopwatch_;
  EvaluationFailure& failure_;
  const int n_, m_;
  const Eigen::VectorXd &xl_, &xu_, &gl_, &gu_;
  const std::vector<char> fixed_;
  const std::vector<RowKind> kind_;
  const Bounds bounds_;

  Derivatives derivatives_;  // at the iterate
  NewtonSystem newton_;
  Iterate point_;  // the iterate, its feasibility kept as it moves
  double mu_ = 1e-2, tau_ = 0.99;  // set by initialize()
  Step step_;
  // Mehrotra's second-order terms Δgap_aff Δz_aff of each bound, taken off μ
  // in the corrector and its second-order corrections; no_cross_ (zero) in any
  // other step.
  PerBound cross_, no_cross_;
  const PerBound* cross_in_use_ = &no_cross_;
  Step saved_;  // a step kept while second-order corrections are tried
  Iterate trial_;           // the trial point
  Eigen::VectorXd soc_c_;   // the rows' residuals of a second-order correction
  // Σ log of the iterate's gaps, kept from the line search that accepted it.
  double log_barrier_ = 0.0;
  bool log_barrier_known_ = false;
  Filter filter_;
  CentralityCorrectors correctors_;
  int iterations_ = 0;
  StartPoint* end_ = nullptr;  // where run() stores the last point
  IterationTrace* trace_ = nullptr;
  IterationRecord record_;  // of the iteration under way
  RestorationPhase restoration_;
};


}  // namespace kleg
