#include "kleg/solvers/ipopt/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <utility>

#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kIpoptInfinity = 1e19;  ///< Ipopt's default nlp_upper_bound_inf
constexpr Number kWarmStartPush = 1e-6;  ///< how far a warm start is pushed inside its bounds

/// Problem seen through Ipopt's TNLP interface (C-style indices). A failed
/// evaluation returns false, and the next iteration stops the solve.
class ProblemTnlp : public Ipopt::TNLP {
 public:
  ProblemTnlp(const Problem& problem, const SolverOptions& options, const StartPoint& start, ProgressPrinter& progress,
              Stopwatch& stopwatch, EvaluationFailure& failure)
      : problem_(problem),
        options_(options),
        start_(start),
        progress_(progress),
        stopwatch_(stopwatch),
        failure_(failure) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = problem_.variableCount();
    m = problem_.constraintCount();
    nnz_jac_g = problem_.jacobianPattern().nonZeros();
    nnz_h_lag = problem_.hessianPattern().nonZeros();
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    const auto clip = [](double v) { return std::clamp(v, -kIpoptInfinity, kIpoptInfinity); };
    for (Index j = 0; j < n; ++j) {
      x_l[j] = clip(problem_.variableLower()[j]);
      x_u[j] = clip(problem_.variableUpper()[j]);
    }
    for (Index r = 0; r < m; ++r) {
      g_l[r] = clip(problem_.constraintLower()[r]);
      g_u[r] = clip(problem_.constraintUpper()[r]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u, Index m,
                          bool init_lambda, Number* lambda) override {
    if ((init_z || init_lambda) && !start_.hasMultipliers()) return false;
    if (init_x) std::copy(start_.x.data(), start_.x.data() + n, x);
    if (init_z) {
      std::copy(start_.lower_multipliers.data(), start_.lower_multipliers.data() + n, z_l);
      std::copy(start_.upper_multipliers.data(), start_.upper_multipliers.data() + n, z_u);
    }
    if (init_lambda) std::copy(start_.row_multipliers.data(), start_.row_multipliers.data() + m, lambda);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    return evaluate([&] { return problem_.objective(x, &f); });
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    return evaluate([&] { return problem_.objectiveGradient(x, grad); });
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return evaluate([&] { return problem_.constraints(x, g); });
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) return copyPattern(problem_.jacobianPattern(), rows, cols);
    return evaluate([&] { return problem_.jacobianValues(x, values); });
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) return copyPattern(problem_.hessianPattern(), rows, cols);
    return evaluate([&] { return problem_.hessianValues(x, obj_factor, lambda, values); });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr, Number inf_du,
                             Number mu, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    barrier_ = mu;
    progress_.iteration({iter, obj_value, inf_pr, inf_du, stopwatch_.seconds()});
    if (failure_.failed()) return false;
    if (stopwatch_.seconds() > options_.time_limit) {
      out_of_time_ = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l, const Number* z_u, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_l_ = Eigen::Map<const Eigen::VectorXd>(z_l, n);
    z_u_ = Eigen::Map<const Eigen::VectorXd>(z_u, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

  /// Empty when Ipopt never reached finalize_solution.
  Eigen::VectorXd& solution() { return x_; }
  /// The multipliers and barrier at the end, into `result` when Ipopt reached finalize_solution.
  void storeMultipliers(SolverResult& result) const {
    if (z_l_.size() == 0) return;  // x_ itself is handed over to the result first
    result.row_multipliers = lambda_;
    result.lower_multipliers = z_l_;
    result.upper_multipliers = z_u_;
    result.barrier = barrier_;
  }
  int iterations() const { return iterations_; }
  bool outOfTime() const { return out_of_time_; }

 private:
  /// Ipopt asks for a pattern once, with values == nullptr.
  static bool copyPattern(const SparsityPattern& pattern, Index* rows, Index* cols) {
    std::copy(pattern.rows.begin(), pattern.rows.end(), rows);
    std::copy(pattern.cols.begin(), pattern.cols.end(), cols);
    return true;
  }

  template <typename Evaluate>
  bool evaluate(Evaluate&& evaluation) {
    return failure_.record(stopwatch_.time(evaluation));
  }

  const Problem& problem_;
  const SolverOptions& options_;
  const StartPoint& start_;
  ProgressPrinter& progress_;
  Stopwatch& stopwatch_;
  EvaluationFailure& failure_;
  Eigen::VectorXd x_, z_l_, z_u_, lambda_;
  double barrier_ = 0.0;
  int iterations_ = 0;
  bool out_of_time_ = false;
};

SolverStatus statusOf(Ipopt::ApplicationReturnStatus status, bool out_of_time) {
  using S = Ipopt::ApplicationReturnStatus;
  if (out_of_time) return SolverStatus::kTimeLimit;
  switch (status) {
    case S::Solve_Succeeded: return SolverStatus::kConverged;
    case S::Solved_To_Acceptable_Level: return SolverStatus::kAcceptable;
    case S::Maximum_Iterations_Exceeded: return SolverStatus::kMaxIterations;
    case S::Maximum_CpuTime_Exceeded: return SolverStatus::kTimeLimit;
    case S::Infeasible_Problem_Detected: return SolverStatus::kInfeasible;
    case S::Diverging_Iterates: return SolverStatus::kDiverged;
    default: return SolverStatus::kError;
  }
}

/// Ipopt relaxes every inequality bound by bound_relax_factor·max(1, |bound|)
/// and may finish that far outside it; a converged plan needs the unscaled
/// violation within the tolerance, so the factor keeps that slack under a
/// tenth of it even for the largest bound (800 N of f_max as a row on uneven
/// ground would otherwise allow 8e-6 N over).
double boundRelaxFactor(const Problem& problem, double tolerance) {
  double largest = 1.0;
  const auto widen = [&largest](const Eigen::VectorXd& bounds) {
    for (Eigen::Index j = 0; j < bounds.size(); ++j)
      if (std::abs(bounds[j]) < kIpoptInfinity) largest = std::max(largest, std::abs(bounds[j]));
  };
  widen(problem.variableLower());
  widen(problem.variableUpper());
  widen(problem.constraintLower());
  widen(problem.constraintUpper());
  return std::min(1e-8, 0.1 * tolerance / largest);
}

const char* describe(Ipopt::ApplicationReturnStatus status, bool out_of_time) {
  using S = Ipopt::ApplicationReturnStatus;
  switch (status) {
    case S::Solve_Succeeded: return "Ipopt: optimal solution found";
    case S::Solved_To_Acceptable_Level: return "Ipopt: solved to acceptable level";
    case S::Infeasible_Problem_Detected: return "Ipopt: converged to a point of local infeasibility";
    case S::Search_Direction_Becomes_Too_Small: return "Ipopt: search direction becomes too small";
    case S::Diverging_Iterates: return "Ipopt: iterates diverging";
    case S::User_Requested_Stop: return out_of_time ? "Ipopt: stopped at the wall-time limit" : "Ipopt: stopped";
    case S::Feasible_Point_Found: return "Ipopt: feasible point found";
    case S::Maximum_Iterations_Exceeded: return "Ipopt: maximum number of iterations exceeded";
    case S::Restoration_Failed: return "Ipopt: restoration phase failed";
    case S::Error_In_Step_Computation: return "Ipopt: error in step computation";
    case S::Maximum_CpuTime_Exceeded: return "Ipopt: maximum CPU time exceeded";
    case S::Not_Enough_Degrees_Of_Freedom: return "Ipopt: not enough degrees of freedom";
    case S::Invalid_Problem_Definition: return "Ipopt: invalid problem definition";
    case S::Invalid_Option: return "Ipopt: invalid option";
    case S::Invalid_Number_Detected: return "Ipopt: invalid number (NaN or Inf) in an evaluation";
    default: return "Ipopt: internal error";
  }
}

}  // namespace

SolverResult IpoptSolver::solve(const Problem& problem, const SolverOptions& options) const {
  StartPoint start;
  start.x = problem.initialGuess();
  return solveFrom(problem, options, start);
}

SolverResult IpoptSolver::solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const {
  Stopwatch stopwatch;
  if (const std::string invalid = options.validate(); !invalid.empty())
    return refuseSolve(name(), problem, options, stopwatch, invalid);
  if (const std::string mismatch = startMismatch(problem, start); !mismatch.empty())
    return refuseSolve(name(), problem, options, stopwatch, mismatch);
  ProgressPrinter progress(options, name());
  EvaluationFailure failure;
  Ipopt::SmartPtr<ProblemTnlp> tnlp = new ProblemTnlp(problem, options, start, progress, stopwatch, failure);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("option_file_name", "");  // no ./ipopt.opt: a plan must not depend on the folder
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("linear_solver", "mumps");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.tolerance);
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetStringValue("hessian_approximation", options.limited_memory ? "limited-memory" : "exact");
  // The KKT systems of a gait are long chains of small blocks: approximate
  // minimum degree orders them with less work than MUMPS' automatic choice,
  // and the least-squares estimate of the initial multipliers and the
  // unconditional refinement step each cost a factorization or solves that
  // these well-scaled problems do not need (refinement still runs whenever
  // the residual asks for it).
  app->Options()->SetIntegerValue("mumps_pivot_order", 0);
  app->Options()->SetNumericValue("constr_mult_init_max", 0.0);
  app->Options()->SetIntegerValue("min_refinement_steps", 0);
  // The initial guess of a gait is already close to its optimum (the trot
  // starts at objective 238 against 242): a small barrier parameter with the
  // bound multipliers on the central path (z = mu / slack) keeps the first
  // steps there instead of pushing far inside the bounds: 30 % fewer
  // iterations across the examples, to the same optima. Quasi-Newton builds
  // its curvature on the way and keeps Ipopt's defaults.
  if (!options.limited_memory) {
    app->Options()->SetStringValue("bound_mult_init_method", "mu-based");
    app->Options()->SetNumericValue("mu_init", 1e-2);
  }
  if (start.hasMultipliers()) {
    // A point near the solution with its multipliers: resume close to
    // where the last solve ended, barely pushed inside the bounds.
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    app->Options()->SetNumericValue("mu_init", start.barrier > 0.0 ? start.barrier : 1e-2);
    app->Options()->SetNumericValue("warm_start_bound_push", kWarmStartPush);
    app->Options()->SetNumericValue("warm_start_slack_bound_push", kWarmStartPush);
    app->Options()->SetNumericValue("warm_start_mult_bound_push", kWarmStartPush);
  }
  app->Options()->SetNumericValue("bound_relax_factor", boundRelaxFactor(problem, options.tolerance));
  if (std::isfinite(options.time_limit)) app->Options()->SetNumericValue("max_cpu_time", options.time_limit);

  // MUMPS, sequential as Debian builds it, keeps state in Fortran module
  // variables: two solves at once in one process corrupt each other.
  static std::mutex mumps;
  const std::lock_guard<std::mutex> one_at_a_time(mumps);
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(tnlp);

  SolverResult result =
      finishSolve(name(), problem, options, stopwatch, failure,
                  {statusOf(status, tnlp->outOfTime()), describe(status, tnlp->outOfTime()), tnlp->iterations(),
                   std::move(tnlp->solution())});
  tnlp->storeMultipliers(result);
  return result;
}

}  // namespace kleg
