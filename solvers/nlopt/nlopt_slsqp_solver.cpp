#include "kleg/solvers/nlopt/nlopt_slsqp_solver.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "kleg/solvers/progress.h"

namespace kleg {
namespace {

using Clock = std::chrono::steady_clock;

/// Line-search evaluations allowed per major iteration before NLopt's own
/// evaluation limit stops the run; SLSQP's line search needs a handful, so
/// this only catches a line search that never ends.
constexpr int kEvaluationsPerIteration = 50;

/// The optimizer, destroyed with its owner.
struct NloptDestroy {
  void operator()(nlopt_opt optimizer) const { nlopt_destroy(optimizer); }
};
using Optimizer = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDestroy>;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// One finite side of a row that is not an equality, written as
/// c(x) = sign·(g_r(x) − bound) ≤ 0: sign +1 for g ≤ g_u, −1 for g ≥ g_l.
struct InequalitySide {
  int row = 0;
  double bound = 0.0;
  double sign = 1.0;
};

/// The rows of g split into SLSQP's two vector constraints: rows with
/// g_l == g_u form h(x) = g(x) − g_u = 0, every other finite side a row of
/// c(x) ≤ 0. Rows free on both sides are left out.
struct RowSplit {
  std::vector<int> equality;
  std::vector<InequalitySide> inequality;
  std::vector<int> equality_slot;  ///< per row: its index in `equality`, −1 if none
  std::vector<int> upper_slot;     ///< per row: its index in `inequality` as g ≤ g_u, −1 if none
  std::vector<int> lower_slot;     ///< per row: its index in `inequality` as g ≥ g_l, −1 if none
};

RowSplit splitRows(const Problem& problem) {
  RowSplit split;
  const int m = problem.constraintCount();
  split.equality_slot.assign(static_cast<std::size_t>(m), -1);
  split.upper_slot.assign(static_cast<std::size_t>(m), -1);
  split.lower_slot.assign(static_cast<std::size_t>(m), -1);
  for (int r = 0; r < m; ++r) {
    const double lower = problem.constraintLower()[r];
    const double upper = problem.constraintUpper()[r];
    if (lower == upper) {
      split.equality_slot[static_cast<std::size_t>(r)] = static_cast<int>(split.equality.size());
      split.equality.push_back(r);
      continue;
    }
    if (std::isfinite(upper)) {
      split.upper_slot[static_cast<std::size_t>(r)] = static_cast<int>(split.inequality.size());
      split.inequality.push_back({r, upper, 1.0});
    }
    if (std::isfinite(lower)) {
      split.lower_slot[static_cast<std::size_t>(r)] = static_cast<int>(split.inequality.size());
      split.inequality.push_back({r, lower, -1.0});
    }
  }
  return split;
}

/// The Problem seen through NLopt's callbacks. SLSQP evaluates the objective
/// first and then both constraint vectors at the same point, so g(x) and its
/// Jacobian are computed once per point and cached. An evaluation that asks
/// for gradients starts a major iteration (the first one is at x0).
class SlsqpEvaluator {
 public:
  SlsqpEvaluator(const Problem& problem, const RowSplit& split, const Eigen::VectorXd& scale,
                 const SolverOptions& options, ProgressPrinter& progress)
      : problem_(problem), split_(split), scale_(scale), options_(options), progress_(progress),
        start_(Clock::now()), y_(problem.variableCount()), x_(problem.variableCount()),
        g_(problem.constraintCount()),
        jacobian_(static_cast<std::size_t>(problem.jacobianPattern().nonZeros())) {}

  void setOptimizer(nlopt_opt optimizer) { optimizer_ = optimizer; }

  /// f and ∂f/∂y = D⁻¹ ∂f/∂x at y.
  double objective(const double* y, double* gradient) {
    const auto t = Clock::now();
    evaluate(y, gradient != nullptr);
    const double f = problem_.objective(x_.data());
    if (gradient != nullptr) {
      problem_.objectiveGradient(x_.data(), gradient);
      for (int j = 0; j < x_.size(); ++j) gradient[j] /= scale_[j];
    }
    evaluation_seconds_ += seconds(t);
    if (gradient != nullptr) startIteration(f);
    return f;
  }

  void equality(unsigned m, double* result, const double* y, double* gradient) {
    const auto t = Clock::now();
    evaluate(y, gradient != nullptr);
    for (unsigned k = 0; k < m; ++k) {
      const int r = split_.equality[k];
      result[k] = g_[r] - problem_.constraintUpper()[r];
    }
    if (gradient != nullptr) scatter(gradient, m, split_.equality_slot, nullptr);
    evaluation_seconds_ += seconds(t);
  }

  void inequality(unsigned m, double* result, const double* y, double* gradient) {
    const auto t = Clock::now();
    evaluate(y, gradient != nullptr);
    for (unsigned k = 0; k < m; ++k) {
      const InequalitySide& side = split_.inequality[k];
      result[k] = side.sign * (g_[side.row] - side.bound);
    }
    if (gradient != nullptr) scatter(gradient, m, split_.upper_slot, &split_.lower_slot);
    evaluation_seconds_ += seconds(t);
  }

  int iterations() const { return std::max(gradient_evaluations_ - 1, 0); }
  bool hitIterationLimit() const { return hit_iteration_limit_; }
  double evaluationSeconds() const { return evaluation_seconds_; }

 private:
  /// x = D⁻¹ y, g(x) and, when asked, the sparse Jacobian, unless cached already.
  void evaluate(const double* y, bool with_jacobian) {
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(y_.size());
    if (!has_point_ || std::memcmp(y, y_.data(), bytes) != 0) {
      std::memcpy(y_.data(), y, bytes);
      x_ = y_.cwiseQuotient(scale_);
      problem_.constraints(x_.data(), g_.data());
      has_point_ = true;
      has_jacobian_ = false;
    }
    if (with_jacobian && !has_jacobian_) {
      problem_.jacobianValues(x_.data(), jacobian_.data());
      has_jacobian_ = true;
    }
  }

  /// Dense row-major m×n gradient (NLopt's layout: ∂c_k/∂y_j at k·n + j) from
  /// the sparse Jacobian, ∂g/∂y_j = ∂g/∂x_j / D_j. Row r enters at `slot`[r] (if ≥ 0) and, for the
  /// inequalities, also at `negated_slot`[r] with the sign flipped
  /// (g ≥ g_l is written c = g_l − g ≤ 0).
  void scatter(double* gradient, unsigned m, const std::vector<int>& slot,
               const std::vector<int>* negated_slot) const {
    const std::size_t n = static_cast<std::size_t>(x_.size());
    std::fill(gradient, gradient + static_cast<std::size_t>(m) * n, 0.0);
    const SparsityPattern& pattern = problem_.jacobianPattern();
    for (std::size_t k = 0; k < jacobian_.size(); ++k) {
      const std::size_t row = static_cast<std::size_t>(pattern.rows[k]);
      const std::size_t col = static_cast<std::size_t>(pattern.cols[k]);
      const double value = jacobian_[k] / scale_[static_cast<Eigen::Index>(col)];
      if (slot[row] >= 0) gradient[static_cast<std::size_t>(slot[row]) * n + col] += value;
      if (negated_slot != nullptr && (*negated_slot)[row] >= 0)
        gradient[static_cast<std::size_t>((*negated_slot)[row]) * n + col] -= value;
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
    progress_.iteration({iteration, f, violation(), std::numeric_limits<double>::quiet_NaN(), seconds(start_)});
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
  const RowSplit& split_;
  const Eigen::VectorXd& scale_;
  const SolverOptions& options_;
  ProgressPrinter& progress_;
  Clock::time_point start_;
  nlopt_opt optimizer_ = nullptr;
  Eigen::VectorXd y_;  ///< the point SLSQP sees, y = D x
  Eigen::VectorXd x_;
  Eigen::VectorXd g_;
  std::vector<double> jacobian_;
  bool has_point_ = false;
  bool has_jacobian_ = false;
  int gradient_evaluations_ = 0;
  bool hit_iteration_limit_ = false;
  double evaluation_seconds_ = 0.0;
};

double objectiveCallback(unsigned, const double* x, double* gradient, void* data) {
  return static_cast<SlsqpEvaluator*>(data)->objective(x, gradient);
}

void equalityCallback(unsigned m, double* result, unsigned, const double* x, double* gradient, void* data) {
  static_cast<SlsqpEvaluator*>(data)->equality(m, result, x, gradient);
}

void inequalityCallback(unsigned m, double* result, unsigned, const double* x, double* gradient, void* data) {
  static_cast<SlsqpEvaluator*>(data)->inequality(m, result, x, gradient);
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

Eigen::VectorXd variableScale(const Problem& problem) {
  const int n = problem.variableCount();
  const SparsityPattern& pattern = problem.hessianPattern();
  std::vector<double> values(static_cast<std::size_t>(pattern.nonZeros()));
  const Eigen::VectorXd no_multipliers = Eigen::VectorXd::Zero(std::max(problem.constraintCount(), 1));
  problem.hessianValues(problem.initialGuess().data(), 1.0, no_multipliers.data(), values.data());
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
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

SolverResult NloptSlsqpSolver::solve(const Problem& problem, const SolverOptions& options) const {
  SolverResult result;
  result.solver = name();
  const auto start = Clock::now();
  const int n = problem.variableCount();
  const RowSplit split = splitRows(problem);
  const double dense_entries =
      static_cast<double>(split.equality.size() + split.inequality.size()) * static_cast<double>(n);

  // x0 inside the bounds: SLSQP keeps its iterates there.
  Eigen::VectorXd x = problem.initialGuess().cwiseMax(problem.variableLower()).cwiseMin(problem.variableUpper());
  result.x = x;
  if (n > kMaxVariables || dense_entries > kMaxJacobianEntries) {
    result.status = SolverStatus::kError;
    result.message = "NLopt SLSQP: the problem is too large for a dense solver (" + std::to_string(n) +
                     " variables, dense Jacobian of " + std::to_string(static_cast<long long>(dense_entries)) +
                     " entries; limits " + std::to_string(kMaxVariables) + " and " +
                     std::to_string(static_cast<long long>(kMaxJacobianEntries)) + "); use ipopt or ceres";
    result.objective = problem.objective(x.data());
    result.max_violation = problem.maxViolation(x.data());
    result.seconds = seconds(start);
    return result;
  }

  const Eigen::VectorXd scale = variableScale(problem);
  const Eigen::VectorXd y_lower = problem.variableLower().cwiseProduct(scale);
  const Eigen::VectorXd y_upper = problem.variableUpper().cwiseProduct(scale);
  Eigen::VectorXd y = x.cwiseProduct(scale);
  ProgressPrinter progress(options, name());
  SlsqpEvaluator evaluator(problem, split, scale, options, progress);
  const Optimizer optimizer(nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n)));
  if (!optimizer) {
    result.status = SolverStatus::kError;
    result.message = "NLopt SLSQP: cannot create the optimizer";
    result.objective = problem.objective(x.data());
    result.max_violation = problem.maxViolation(x.data());
    result.seconds = seconds(start);
    return result;
  }
  evaluator.setOptimizer(optimizer.get());
  nlopt_set_min_objective(optimizer.get(), objectiveCallback, &evaluator);
  nlopt_set_lower_bounds(optimizer.get(), y_lower.data());
  nlopt_set_upper_bounds(optimizer.get(), y_upper.data());
  // A point counts as feasible for NLopt (and its ftol/xtol tests) only when
  // every row is within the tolerance, the same unscaled measure as maxViolation.
  if (!split.equality.empty()) {
    const std::vector<double> tol(split.equality.size(), options.tolerance);
    nlopt_add_equality_mconstraint(optimizer.get(), static_cast<unsigned>(split.equality.size()), equalityCallback,
                                   &evaluator, tol.data());
  }
  if (!split.inequality.empty()) {
    const std::vector<double> tol(split.inequality.size(), options.tolerance);
    nlopt_add_inequality_mconstraint(optimizer.get(), static_cast<unsigned>(split.inequality.size()),
                                     inequalityCallback, &evaluator, tol.data());
  }
  nlopt_set_ftol_rel(optimizer.get(), options.tolerance);
  nlopt_set_xtol_rel(optimizer.get(), options.tolerance);
  nlopt_set_maxeval(optimizer.get(), kEvaluationsPerIteration * (options.max_iterations + 1));
  if (std::isfinite(options.time_limit)) nlopt_set_maxtime(optimizer.get(), options.time_limit);

  double minimum = 0.0;
  const nlopt_result code = nlopt_optimize(optimizer.get(), y.data(), &minimum);

  result.seconds = seconds(start);
  result.evaluation_seconds = evaluator.evaluationSeconds();
  result.iterations = std::min(evaluator.iterations(), options.max_iterations);
  result.message = describe(code, evaluator.hitIterationLimit(), optimizer.get());
  result.x = y.cwiseQuotient(scale).cwiseMax(problem.variableLower()).cwiseMin(problem.variableUpper());
  result.objective = problem.objective(result.x.data());
  result.max_violation = problem.maxViolation(result.x.data());
  result.status = confirmConvergence(statusOf(code, evaluator.hitIterationLimit()), result.max_violation,
                                     options.tolerance);
  if (result.status == SolverStatus::kAcceptable &&
      result.max_violation > std::max(options.tolerance, kAcceptableViolation)) {
    result.status = SolverStatus::kInfeasible;
    result.message += "; the point violates the constraints";
  }
  return result;
}

}  // namespace kleg
