#include "kleg/solvers/nlopt/nlopt_slsqp_solver.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "kleg/solvers/constraint_rows.h"
#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {
namespace {

/// Line-search evaluations allowed per major iteration before NLopt's own
/// evaluation limit stops the run; SLSQP's line search needs a handful, so
/// this only catches a line search that never ends.
constexpr int kEvaluationsPerIteration = 50;

/// The optimizer, destroyed with its owner.
struct NloptDestroy {
  void operator()(nlopt_opt optimizer) const { nlopt_destroy(optimizer); }
};
using Optimizer = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDestroy>;

/// The Problem seen through NLopt's callbacks. SLSQP evaluates the objective
/// first and then both constraint vectors at the same point, so g(x) and its
/// Jacobian are computed once per point and cached. An evaluation that asks
/// for gradients starts a major iteration (the first one is at x0). A failed
/// evaluation forces NLopt to stop.
class SlsqpEvaluator {
 public:
  SlsqpEvaluator(const Problem& problem, const ConstraintRows& rows, const Eigen::VectorXd& scale,
                 const SolverOptions& options, ProgressPrinter& progress, Stopwatch& stopwatch,
                 EvaluationFailure& failure)
      : problem_(problem), rows_(rows), scale_(scale), options_(options), progress_(progress),
        stopwatch_(stopwatch), failure_(failure), y_(problem.variableCount()), x_(problem.variableCount()),
        g_(problem.constraintCount()),
        jacobian_(static_cast<std::size_t>(problem.jacobianPattern().nonZeros())),
        row_starts_(rowStarts(problem.jacobianPattern(), problem.constraintCount())) {}

  void setOptimizer(nlopt_opt optimizer) { optimizer_ = optimizer; }

  /// f and ∂f/∂y = D⁻¹ ∂f/∂x at y.
  double objective(const double* y, double* gradient) {
    double f = HUGE_VAL;
    const bool ok = stopwatch_.time([&] {
      if (!evaluate(y, gradient != nullptr) || !check(problem_.objective(x_.data(), &f))) return false;
      if (gradient == nullptr) return true;
      if (!check(problem_.objectiveGradient(x_.data(), gradient))) return false;
      for (int j = 0; j < x_.size(); ++j) gradient[j] /= scale_[j];
      return true;
    });
    if (ok && gradient != nullptr) startIteration(f);
    return f;
  }

  /// c(x) and its gradient for `sides`, one of the two vector constraints.
  void constraints(const std::vector<ConstraintSide>& sides, double* result, const double* y, double* gradient) {
    stopwatch_.time([&] {
      if (!evaluate(y, gradient != nullptr)) return false;
      for (std::size_t k = 0; k < sides.size(); ++k) result[k] = sides[k].value(g_[sides[k].row]);
      if (gradient != nullptr) scatter(gradient, sides);
      return true;
    });
  }

  const ConstraintRows& rows() const { return rows_; }
  int iterations() const { return std::max(gradient_evaluations_ - 1, 0); }
  bool hitIterationLimit() const { return hit_iteration_limit_; }

  /// Ends the run on something that went wrong outside the Problem.
  void fail(const std::string& what) {
    (void)check(EvaluationStatus(EvaluationStatus::Kind::kThrew, what));
  }

 private:
  /// Records `status`; on a failure, asks NLopt to stop and forgets the cached point.
  bool check(const EvaluationStatus& status) {
    if (failure_.record(status)) return true;
    has_point_ = false;
    nlopt_force_stop(optimizer_);
    return false;
  }

  /// x = D⁻¹ y, g(x) and, when asked, the sparse Jacobian, unless cached already.
  bool evaluate(const double* y, bool with_jacobian) {
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(y_.size());
    if (!has_point_ || std::memcmp(y, y_.data(), bytes) != 0) {
      std::memcpy(y_.data(), y, bytes);
      x_ = y_.cwiseQuotient(scale_);
      has_jacobian_ = false;
      if (!check(problem_.constraints(x_.data(), g_.data()))) return false;
      has_point_ = true;
    }
    if (with_jacobian && !has_jacobian_) {
      if (!check(problem_.jacobianValues(x_.data(), jacobian_.data()))) return false;
      has_jacobian_ = true;
    }
    return true;
  }

  /// Dense row-major gradient of `sides` (NLopt's layout: ∂c_k/∂y_j at k·n + j)
  /// from the sparse Jacobian: ∂c_k/∂y_j = sign_k ∂g_r/∂x_j / D_j.
  void scatter(double* gradient, const std::vector<ConstraintSide>& sides) const {
    const std::size_t n = static_cast<std::size_t>(x_.size());
    std::fill(gradient, gradient + sides.size() * n, 0.0);
    const SparsityPattern& pattern = problem_.jacobianPattern();
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const std::size_t row = static_cast<std::size_t>(sides[k].row);
      for (int e = row_starts_[row]; e < row_starts_[row + 1]; ++e) {
        const std::size_t col = static_cast<std::size_t>(pattern.cols[static_cast<std::size_t>(e)]);
        gradient[k * n + col] +=
            sides[k].sign() * (jacobian_[static_cast<std::size_t>(e)] / scale_[static_cast<Eigen::Index>(col)]);
      }
    }
  }

  /// Progress for the major iteration that begins at the cached point; past
  /// the iteration budget, asks NLopt to stop (it then returns the best point so far).
  void startIteration(double f) {
    const int iteration = gradient_evaluations_++;
    if (iteration > options_.max_iterations) {
      hit_iteration_limit_ = true;
      nlopt_force_stop(optimizer_);
      return;
    }
    progress_.iteration({iteration, f, violation(), std::numeric_limits<double>::quiet_NaN(), stopwatch_.seconds()});
  }

  /// max_r max(g_l − g, g − g_u, 0) and the bound violations, from the cache.
  double violation() const {
    double worst = 0.0;
    for (int r = 0; r < g_.size(); ++r)
      worst = std::max({worst, problem_.constraintLower()[r] - g_[r], g_[r] - problem_.constraintUpper()[r]});
    for (int j = 0; j < x_.size(); ++j)
      worst = std::max({worst, problem_.variableLower()[j] - x_[j], x_[j] - problem_.variableUpper()[j]});
    return worst;
  }

  const Problem& problem_;
  const ConstraintRows& rows_;
  const Eigen::VectorXd& scale_;
  const SolverOptions& options_;
  ProgressPrinter& progress_;
  Stopwatch& stopwatch_;
  EvaluationFailure& failure_;
  nlopt_opt optimizer_ = nullptr;
  Eigen::VectorXd y_;  ///< the point SLSQP sees, y = D x
  Eigen::VectorXd x_;
  Eigen::VectorXd g_;
  std::vector<double> jacobian_;
  std::vector<int> row_starts_;  ///< of the Jacobian pattern
  bool has_point_ = false;
  bool has_jacobian_ = false;
  int gradient_evaluations_ = 0;
  bool hit_iteration_limit_ = false;
};

/// NLopt is C: nothing may throw through it.
template <typename Call>
void guarded(void* data, Call&& call) noexcept {
  auto* evaluator = static_cast<SlsqpEvaluator*>(data);
  try {
    call(*evaluator);
  } catch (const std::exception& e) {
    evaluator->fail(std::string("an NLopt callback threw: ") + e.what());
  } catch (...) {
    evaluator->fail("an NLopt callback threw");
  }
}

double objectiveCallback(unsigned, const double* x, double* gradient, void* data) {
  double f = HUGE_VAL;
  guarded(data, [&](SlsqpEvaluator& evaluator) { f = evaluator.objective(x, gradient); });
  return f;
}

void equalityCallback(unsigned, double* result, unsigned, const double* x, double* gradient, void* data) {
  guarded(data, [&](SlsqpEvaluator& evaluator) {
    evaluator.constraints(evaluator.rows().equalities, result, x, gradient);
  });
}

void inequalityCallback(unsigned, double* result, unsigned, const double* x, double* gradient, void* data) {
  guarded(data, [&](SlsqpEvaluator& evaluator) {
    evaluator.constraints(evaluator.rows().inequalities, result, x, gradient);
  });
}

SolverStatus statusOf(nlopt_result code, bool hit_iteration_limit) {
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: return SolverStatus::kConverged;
    case NLOPT_MAXEVAL_REACHED: return SolverStatus::kMaxIterations;
    case NLOPT_MAXTIME_REACHED: return SolverStatus::kTimeLimit;
    case NLOPT_FORCED_STOP: return hit_iteration_limit ? SolverStatus::kMaxIterations : SolverStatus::kError;
    default: return SolverStatus::kError;
  }
}

/// Variable scaling y = D x with D_j = √(∂²f/∂x_j²), the objective's own
/// curvature, clamped to [kMinScale, kMaxScale]; 1 where f does not depend
/// on x_j. SLSQP's quasi-Newton Hessian starts from the identity, so in y it
/// starts close to the true objective Hessian instead of being off by the
/// ratio of the weights (w_F against w_S spans five decades).
constexpr double kMinScale = 1e-3;
constexpr double kMaxScale = 1e3;

Eigen::VectorXd variableScale(const Problem& problem, EvaluationFailure& failure) {
  const int n = problem.variableCount();
  const SparsityPattern& pattern = problem.hessianPattern();
  std::vector<double> values(static_cast<std::size_t>(pattern.nonZeros()));
  const Eigen::VectorXd no_multipliers = Eigen::VectorXd::Zero(std::max(problem.constraintCount(), 1));
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  if (!failure.record(problem.hessianValues(problem.initialGuess().data(), 1.0, no_multipliers.data(), values.data())))
    return scale;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const int j = pattern.rows[k];
    if (j == pattern.cols[k] && values[k] > 0.0) scale[j] = std::clamp(std::sqrt(values[k]), kMinScale, kMaxScale);
  }
  return scale;
}

std::string describe(nlopt_result code, bool hit_iteration_limit, nlopt_opt optimizer) {
  std::string text = "NLopt SLSQP: ";
  switch (code) {
    case NLOPT_SUCCESS: text += "success"; break;
    case NLOPT_STOPVAL_REACHED: text += "objective reached the stop value"; break;
    case NLOPT_FTOL_REACHED: text += "relative objective change below the tolerance"; break;
    case NLOPT_XTOL_REACHED: text += "relative step below the tolerance"; break;
    case NLOPT_MAXEVAL_REACHED: text += "evaluation limit reached"; break;
    case NLOPT_MAXTIME_REACHED: text += "wall-time limit reached"; break;
    case NLOPT_FORCED_STOP:
      text += hit_iteration_limit ? "maximum number of iterations exceeded" : "stopped";
      break;
    case NLOPT_ROUNDOFF_LIMITED: text += "roundoff limited the progress (singular or rank-deficient QP)"; break;
    case NLOPT_OUT_OF_MEMORY: text += "out of memory"; break;
    case NLOPT_INVALID_ARGS: text += "invalid arguments"; break;
    default: text += "failure"; break;
  }
  const char* detail = nlopt_get_errmsg(optimizer);
  if (detail != nullptr && code < 0 && code != NLOPT_FORCED_STOP) text += std::string(" (") + detail + ")";
  return text;
}

}  // namespace

SolverResult NloptSlsqpSolver::solveAt(const Problem& problem, const SolverOptions& options, const Eigen::VectorXd& guess) const {
  Stopwatch stopwatch;
  if (const std::string invalid = options.validate(); !invalid.empty())
    return refuseSolve(name(), problem, options, stopwatch, invalid);
  const int n = problem.variableCount();
  const ConstraintRows rows = splitConstraintRows(problem);
  const double dense_entries =
      static_cast<double>(rows.equalities.size() + rows.inequalities.size()) * static_cast<double>(n);

  // x0 inside the bounds: SLSQP keeps its iterates there.
  const Eigen::VectorXd x0 =
      guess.cwiseMax(problem.variableLower()).cwiseMin(problem.variableUpper());
  EvaluationFailure failure;
  if (n > kMaxVariables || dense_entries > kMaxJacobianEntries) {
    const std::string message =
        "NLopt SLSQP: the problem is too large for a dense solver (" + std::to_string(n) +
        " variables, dense Jacobian of " + std::to_string(static_cast<long long>(dense_entries)) + " entries; limits " +
        std::to_string(kMaxVariables) + " and " + std::to_string(static_cast<long long>(kMaxJacobianEntries)) +
        "); use ipopt or ceres";
    return finishSolve(name(), problem, options, stopwatch, failure, {SolverStatus::kError, message, 0, x0});
  }

  const Eigen::VectorXd scale = variableScale(problem, failure);
  if (failure.failed())
    return finishSolve(name(), problem, options, stopwatch, failure,
                       {SolverStatus::kError, "NLopt SLSQP: not started", 0, x0});
  const Eigen::VectorXd y_lower = problem.variableLower().cwiseProduct(scale);
  const Eigen::VectorXd y_upper = problem.variableUpper().cwiseProduct(scale);
  Eigen::VectorXd y = x0.cwiseProduct(scale);
  ProgressPrinter progress(options, name());
  SlsqpEvaluator evaluator(problem, rows, scale, options, progress, stopwatch, failure);
  const Optimizer optimizer(nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n)));
  if (!optimizer)
    return finishSolve(name(), problem, options, stopwatch, failure,
                       {SolverStatus::kError, "NLopt SLSQP: cannot create the optimizer", 0, x0});
  evaluator.setOptimizer(optimizer.get());
  nlopt_set_min_objective(optimizer.get(), objectiveCallback, &evaluator);
  nlopt_set_lower_bounds(optimizer.get(), y_lower.data());
  nlopt_set_upper_bounds(optimizer.get(), y_upper.data());
  // A point counts as feasible for NLopt (and its ftol/xtol tests) only when
  // every row is within the tolerance, the same unscaled measure as maxViolation.
  if (!rows.equalities.empty()) {
    const std::vector<double> tol(rows.equalities.size(), options.tolerance);
    nlopt_add_equality_mconstraint(optimizer.get(), static_cast<unsigned>(rows.equalities.size()), equalityCallback,
                                   &evaluator, tol.data());
  }
  if (!rows.inequalities.empty()) {
    const std::vector<double> tol(rows.inequalities.size(), options.tolerance);
    nlopt_add_inequality_mconstraint(optimizer.get(), static_cast<unsigned>(rows.inequalities.size()),
                                     inequalityCallback, &evaluator, tol.data());
  }
  nlopt_set_ftol_rel(optimizer.get(), options.tolerance);
  nlopt_set_xtol_rel(optimizer.get(), options.tolerance);
  nlopt_set_maxeval(optimizer.get(), kEvaluationsPerIteration * (options.max_iterations + 1));
  if (std::isfinite(options.time_limit)) nlopt_set_maxtime(optimizer.get(), options.time_limit);

  double minimum = 0.0;
  const nlopt_result code = nlopt_optimize(optimizer.get(), y.data(), &minimum);

  SolverResult result = finishSolve(
      name(), problem, options, stopwatch, failure,
      {statusOf(code, evaluator.hitIterationLimit()), describe(code, evaluator.hitIterationLimit(), optimizer.get()),
       std::min(evaluator.iterations(), options.max_iterations),
       y.cwiseQuotient(scale).cwiseMax(problem.variableLower()).cwiseMin(problem.variableUpper())});
  if (result.status == SolverStatus::kAcceptable &&
      result.max_violation > std::max(options.tolerance, kAcceptableViolation)) {
    result.status = SolverStatus::kInfeasible;
    result.message += "; the point violates the constraints";
  }
  return result;
}

}  // namespace kleg
