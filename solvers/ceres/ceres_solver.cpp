#include "kleg/solvers/ceres/ceres_solver.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "kleg/solvers/progress.h"

namespace kleg {
namespace {

using Clock = std::chrono::steady_clock;

/// Augmented-Lagrangian schedule. ρ multiplies squared constraint values
/// against the objective's squared residuals (both ½‖·‖²), so it is a pure
/// number; it starts moderate so the first inner solve stays well conditioned.
constexpr double kInitialPenalty = 1e3;
constexpr double kPenaltyGrowth = 10.0;
/// ρ stops here: beyond it the normal equations lose about log10(ρ) digits.
constexpr double kMaxPenalty = 1e10;
/// The penalty grows unless the violation fell below this fraction of the last one.
constexpr double kRequiredDecrease = 0.25;
constexpr int kMaxOuterIterations = 30;

/// Inner (Levenberg–Marquardt) stopping tests: tight, since the multiplier
/// update is only as good as the inner minimum it starts from.
constexpr double kInnerFunctionTolerance = 1e-14;   ///< relative cost change
constexpr double kInnerGradientTolerance = 1e-12;   ///< projected gradient, max norm
constexpr double kInnerParameterTolerance = 1e-12;  ///< relative step
constexpr int kThreads = 1;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// g(x), its Jacobian and the objective residuals r(x), computed once per
/// point Ceres visits; every residual block reads its row from here. Ceres
/// writes the point into `x` (the parameter blocks are its scalars) before
/// it calls PrepareForEvaluation.
class EvaluationCache : public ceres::EvaluationCallback {
 public:
  EvaluationCache(const Problem& problem, std::vector<double>& x)
      : problem_(problem), x_(x), g_(static_cast<std::size_t>(problem.constraintCount())),
        r_(static_cast<std::size_t>(problem.residualCount())),
        jacobian_(static_cast<std::size_t>(problem.jacobianPattern().nonZeros())) {}

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    const auto t = Clock::now();
    if (new_evaluation_point || !has_values_) {
      problem_.constraints(x_.data(), g_.data());
      problem_.residuals(x_.data(), r_.data());
      has_values_ = true;
      has_jacobian_ = false;
    }
    if (evaluate_jacobians && !has_jacobian_) {
      problem_.jacobianValues(x_.data(), jacobian_.data());
      has_jacobian_ = true;
    }
    evaluation_seconds_ += seconds(t);
  }

  double constraint(int row) const { return g_[static_cast<std::size_t>(row)]; }
  double residual(int row) const { return r_[static_cast<std::size_t>(row)]; }
  double jacobian(int entry) const { return jacobian_[static_cast<std::size_t>(entry)]; }
  double residualJacobian(int entry) const {
    return problem_.residualJacobianValues()[static_cast<std::size_t>(entry)];
  }
  double evaluationSeconds() const { return evaluation_seconds_; }

 private:
  const Problem& problem_;
  std::vector<double>& x_;
  std::vector<double> g_, r_, jacobian_;
  bool has_values_ = false;
  bool has_jacobian_ = false;
  double evaluation_seconds_ = 0.0;
};

/// ρ and one multiplier per term, shared by all residual blocks and changed
/// only between inner solves.
struct Multipliers {
  double penalty = kInitialPenalty;
  std::vector<double> values;
};

enum class TermKind { kObjective, kEquality, kUpper, kLower };

/// One scalar residual: an objective residual r_j, an equality row
/// √ρ (g − b + λ/ρ), or one side of an inequality row √ρ max(0, c + μ/ρ) with
/// c = g − g_u (upper) or g_l − g (lower). Its parameter blocks are the free
/// scalars the row depends on, so Ceres sees the exact sparsity.
class TermResidual : public ceres::CostFunction {
 public:
  TermResidual(const EvaluationCache& cache, const Multipliers& multipliers, TermKind kind, int row, double bound,
               int term, std::vector<int> entries)
      : cache_(cache), multipliers_(multipliers), kind_(kind), row_(row), bound_(bound), term_(term),
        entries_(std::move(entries)) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(entries_.size(), 1);
  }

  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (kind_ == TermKind::kObjective) {
      residuals[0] = cache_.residual(row_);
      if (jacobians != nullptr)
        for (std::size_t k = 0; k < entries_.size(); ++k)
          if (jacobians[k] != nullptr) jacobians[k][0] = cache_.residualJacobian(entries_[k]);
      return true;
    }
    const double rho = multipliers_.penalty;
    const double shift = multipliers_.values[static_cast<std::size_t>(term_)] / rho;
    const double g = cache_.constraint(row_);
    double value = 0.0;
    double slope = std::sqrt(rho);  // ∂residual/∂g
    switch (kind_) {
      case TermKind::kEquality: value = g - bound_ + shift; break;
      case TermKind::kUpper: value = std::max(0.0, g - bound_ + shift); break;
      case TermKind::kLower:
        value = std::max(0.0, bound_ - g + shift);
        slope = -slope;
        break;
      case TermKind::kObjective: break;
    }
    residuals[0] = std::sqrt(rho) * value;
    const bool active = kind_ == TermKind::kEquality || value > 0.0;
    if (jacobians != nullptr)
      for (std::size_t k = 0; k < entries_.size(); ++k)
        if (jacobians[k] != nullptr) jacobians[k][0] = active ? slope * cache_.jacobian(entries_[k]) : 0.0;
    return true;
  }

 private:
  const EvaluationCache& cache_;
  const Multipliers& multipliers_;
  TermKind kind_;
  int row_;
  double bound_;
  int term_;                  ///< index into Multipliers::values (constraint terms)
  std::vector<int> entries_;  ///< per parameter block: its entry in the row's Jacobian
};

/// The constraint side of a term, for the multiplier update.
struct ConstraintTerm {
  TermKind kind;
  int row;
  double bound;
};

/// First entry of every row in a pattern sorted by (row, col); rows + 1 values.
std::vector<int> rowStarts(const SparsityPattern& pattern, int rows) {
  std::vector<int> starts(static_cast<std::size_t>(rows) + 1, 0);
  for (int r : pattern.rows) ++starts[static_cast<std::size_t>(r) + 1];
  for (std::size_t r = 0; r < static_cast<std::size_t>(rows); ++r) starts[r + 1] += starts[r];
  return starts;
}

/// Everything one run needs: the Ceres problem over the scalars of x that
/// are free (x_l < x_u); fixed scalars keep their value and enter no block.
class SoftConstraintProblem {
 public:
  SoftConstraintProblem(const Problem& problem, std::vector<double>& x)
      : problem_(problem), x_(x), cache_(problem, x), ceres_problem_(problemOptions(&cache_)) {
    const int n = problem.variableCount();
    free_.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j)
      free_[static_cast<std::size_t>(j)] = problem.variableLower()[j] < problem.variableUpper()[j];

    const SparsityPattern& objective = problem.residualJacobianPattern();
    const std::vector<int> objective_starts = rowStarts(objective, problem.residualCount());
    for (int row = 0; row < problem.residualCount(); ++row)
      addTerm(objective, objective_starts, TermKind::kObjective, row, 0.0);

    const SparsityPattern& jacobian = problem.jacobianPattern();
    const std::vector<int> starts = rowStarts(jacobian, problem.constraintCount());
    for (int row = 0; row < problem.constraintCount(); ++row) {
      const double lower = problem.constraintLower()[row];
      const double upper = problem.constraintUpper()[row];
      if (lower == upper) {
        addTerm(jacobian, starts, TermKind::kEquality, row, upper);
        continue;
      }
      if (std::isfinite(upper)) addTerm(jacobian, starts, TermKind::kUpper, row, upper);
      if (std::isfinite(lower)) addTerm(jacobian, starts, TermKind::kLower, row, lower);
    }
    multipliers_.values.assign(terms_.size(), 0.0);

    for (int j = 0; j < n; ++j) {
      double* block = &x_[static_cast<std::size_t>(j)];
      if (!free_[static_cast<std::size_t>(j)] || !ceres_problem_.HasParameterBlock(block)) continue;
      const double lower = problem.variableLower()[j];
      const double upper = problem.variableUpper()[j];
      if (std::isfinite(lower)) ceres_problem_.SetParameterLowerBound(block, 0, lower);
      if (std::isfinite(upper)) ceres_problem_.SetParameterUpperBound(block, 0, upper);
    }
  }

  ceres::Problem& ceres() { return ceres_problem_; }
  Multipliers& multipliers() { return multipliers_; }
  double evaluationSeconds() const { return cache_.evaluationSeconds() + update_seconds_; }

  /// λ ← λ + ρ (g − b); μ ← max(0, μ + ρ c) at the current x.
  void updateMultipliers() {
    const auto t = Clock::now();
    std::vector<double> g(static_cast<std::size_t>(problem_.constraintCount()));
    problem_.constraints(x_.data(), g.data());
    const double rho = multipliers_.penalty;
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      const ConstraintTerm& term = terms_[k];
      const double value = g[static_cast<std::size_t>(term.row)];
      double& multiplier = multipliers_.values[k];
      switch (term.kind) {
        case TermKind::kEquality: multiplier += rho * (value - term.bound); break;
        case TermKind::kUpper: multiplier = std::max(0.0, multiplier + rho * (value - term.bound)); break;
        case TermKind::kLower: multiplier = std::max(0.0, multiplier + rho * (term.bound - value)); break;
        case TermKind::kObjective: break;
      }
    }
    update_seconds_ += seconds(t);
  }

 private:
  static ceres::Problem::Options problemOptions(ceres::EvaluationCallback* callback) {
    ceres::Problem::Options options;
    options.evaluation_callback = callback;
    return options;
  }

  /// One residual block for `row` of `pattern` over its free columns; a row
  /// on fixed scalars only is constant and left out.
  void addTerm(const SparsityPattern& pattern, const std::vector<int>& starts, TermKind kind, int row,
               double bound) {
    std::vector<int> entries;
    std::vector<double*> blocks;
    for (int k = starts[static_cast<std::size_t>(row)]; k < starts[static_cast<std::size_t>(row) + 1]; ++k) {
      const int col = pattern.cols[static_cast<std::size_t>(k)];
      if (!free_[static_cast<std::size_t>(col)]) continue;
      entries.push_back(k);
      blocks.push_back(&x_[static_cast<std::size_t>(col)]);
    }
    if (blocks.empty()) return;
    int term = -1;
    if (kind != TermKind::kObjective) {
      term = static_cast<int>(terms_.size());
      terms_.push_back({kind, row, bound});
    }
    ceres_problem_.AddResidualBlock(
        new TermResidual(cache_, multipliers_, kind, row, bound, term, std::move(entries)), nullptr, blocks);
  }

  const Problem& problem_;
  std::vector<double>& x_;
  std::vector<bool> free_;
  EvaluationCache cache_;
  Multipliers multipliers_;
  std::vector<ConstraintTerm> terms_;
  ceres::Problem ceres_problem_;
  double update_seconds_ = 0.0;
};

ceres::Solver::Options innerOptions() {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else {
    options.linear_solver_type = ceres::CGNR;
  }
  options.function_tolerance = kInnerFunctionTolerance;
  options.gradient_tolerance = kInnerGradientTolerance;
  options.parameter_tolerance = kInnerParameterTolerance;
  options.num_threads = kThreads;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

std::string describe(int outer, double penalty, const std::string& ending, const ceres::Solver::Summary& inner) {
  char text[160];
  std::snprintf(text, sizeof text, "Ceres augmented Lagrangian: %s after %d outer iterations (penalty %.1e); ",
                ending.c_str(), outer, penalty);
  return text + ("last inner solve: " + inner.message);
}

}  // namespace

SolverResult CeresSoftConstraintSolver::solve(const Problem& problem, const SolverOptions& options) const {
  SolverResult result;
  result.solver = name();
  const auto start = Clock::now();
  ProgressPrinter progress(options, name());

  // x0 inside the bounds (Ceres requires it); fixed scalars at their value.
  const Eigen::VectorXd x0 =
      problem.initialGuess().cwiseMax(problem.variableLower()).cwiseMin(problem.variableUpper());
  std::vector<double> x(x0.data(), x0.data() + x0.size());
  SoftConstraintProblem soft(problem, x);
  ceres::Solver::Options inner_options = innerOptions();
  const double ceres_time_cap = inner_options.max_solver_time_in_seconds;  // Ceres' own "no limit"

  SolverStatus backend_status = SolverStatus::kError;
  std::string ending = "stopped";
  ceres::Solver::Summary inner;
  double violation = problem.maxViolation(x.data());
  double previous_violation = violation;
  int outer = 0;
  while (true) {
    const int budget = options.max_iterations - result.iterations;
    const double time_left = options.time_limit - seconds(start);
    if (budget <= 0 || time_left <= 0.0) {
      backend_status = budget <= 0 ? SolverStatus::kMaxIterations : SolverStatus::kTimeLimit;
      ending = budget <= 0 ? "iteration budget spent" : "wall-time limit reached";
      break;
    }
    inner_options.max_num_iterations = budget;
    inner_options.max_solver_time_in_seconds = std::min(time_left, ceres_time_cap);
    ceres::Solve(inner_options, &soft.ceres(), &inner);
    ++outer;
    // summary.iterations holds iteration 0 (the start point) and one entry per step.
    result.iterations += std::max(static_cast<int>(inner.iterations.size()) - 1, 0);
    violation = problem.maxViolation(x.data());
    progress.iteration({result.iterations, problem.objective(x.data()), violation,
                        std::numeric_limits<double>::quiet_NaN(), seconds(start)});

    if (inner.termination_type == ceres::FAILURE || inner.termination_type == ceres::USER_FAILURE) {
      backend_status = SolverStatus::kError;
      ending = "inner solve failed";
      break;
    }
    if (inner.termination_type != ceres::CONVERGENCE) {
      // NO_CONVERGENCE: Ceres ran out of the iterations or the time it was given.
      const bool spent = result.iterations >= options.max_iterations;
      backend_status = spent ? SolverStatus::kMaxIterations : SolverStatus::kTimeLimit;
      ending = spent ? "iteration budget spent" : "wall-time limit reached";
      break;
    }
    if (violation <= options.tolerance) {
      backend_status = SolverStatus::kConverged;
      ending = "violation within the tolerance";
      break;
    }
    const bool stalled = violation > kRequiredDecrease * previous_violation;
    if (outer >= kMaxOuterIterations || (stalled && soft.multipliers().penalty >= kMaxPenalty)) {
      const bool close = violation <= std::max(options.tolerance, kAcceptableViolation);
      backend_status = close ? SolverStatus::kAcceptable : SolverStatus::kInfeasible;
      ending = outer >= kMaxOuterIterations ? "outer-iteration limit reached" : "penalty at its limit";
      break;
    }
    soft.updateMultipliers();
    if (stalled) soft.multipliers().penalty = std::min(kPenaltyGrowth * soft.multipliers().penalty, kMaxPenalty);
    previous_violation = violation;
  }

  result.seconds = seconds(start);
  result.evaluation_seconds = soft.evaluationSeconds();
  result.message = describe(outer, soft.multipliers().penalty, ending, inner);
  result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  result.objective = problem.objective(result.x.data());
  result.max_violation = problem.maxViolation(result.x.data());
  result.status = confirmConvergence(backend_status, result.max_violation, options.tolerance);
  return result;
}

}  // namespace kleg
