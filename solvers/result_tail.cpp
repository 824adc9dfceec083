#include "kleg/solvers/result_tail.h"

#include <limits>
#include <utility>

namespace kleg {

SolverResult finishSolve(const std::string& solver, const Problem& problem, const SolverOptions& options,
                         const Stopwatch& stopwatch, const EvaluationFailure& failure, BackendEnd end) {
  SolverResult result;
  result.solver = solver;
  result.seconds = stopwatch.seconds();
  result.evaluation_seconds = stopwatch.evaluationSeconds();
  result.iterations = end.iterations;
  result.message = std::move(end.message);
  result.x = end.x.size() == problem.variableCount() ? std::move(end.x) : problem.initialGuess();

  EvaluationFailure failed = failure;
  if (!failed.record(problem.objective(result.x.data(), &result.objective)))
    result.objective = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd g(problem.constraintCount());
  result.max_violation = failed.record(problem.constraints(result.x.data(), g.data()))
                             ? problem.maxViolation(result.x.data(), g.data())
                             : std::numeric_limits<double>::infinity();

  result.status = confirmConvergence(end.status, result.max_violation, options.tolerance);
  if (failed.failed()) {
    result.status = SolverStatus::kError;
    result.message += (result.message.empty() ? "" : "; ") + failed.message();
  }
  return result;
}

RefusedSetting foreignSetting(const std::string& solver, const SolverOptions& options, int index) {
  return {index, "the solver is " + solver + ", which reads no solver." + options.backend_settings[index].section +
                     " settings"};
}

RefusedSetting Solver::checkOptions(const SolverOptions& options) const {
  if (options.backend_settings.empty()) return {};
  return foreignSetting(name(), options, 0);
}

std::string startMismatch(const Problem& problem, const StartPoint& start) {
  const Eigen::Index n = problem.variableCount(), m = problem.constraintCount();
  if (start.x.size() != n)
    return "a start of " + std::to_string(start.x.size()) + " values for " + std::to_string(n) + " variables";
  const bool none = start.row_multipliers.size() == 0 && start.lower_multipliers.size() == 0 &&
                    start.upper_multipliers.size() == 0;
  if (!none && (start.row_multipliers.size() != m || start.lower_multipliers.size() != n ||
                start.upper_multipliers.size() != n))
    return "start multipliers that do not fit " + std::to_string(m) + " rows and " + std::to_string(n) + " variables";
  return {};
}

SolverResult refuseSolve(const std::string& solver, const Problem& problem, const SolverOptions& options,
                         const Stopwatch& stopwatch, const std::string& message) {
  return finishSolve(solver, problem, options, stopwatch, EvaluationFailure{}, {SolverStatus::kError, message, 0, {}});
}

}  // namespace kleg
