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
  (void)failed.record(problem.constraints(result.x.data(), g.data()));
  result.max_violation = problem.maxViolation(result.x.data());

  result.status = confirmConvergence(end.status, result.max_violation, options.tolerance);
  if (failed.failed()) {
    result.status = SolverStatus::kError;
    result.message += (result.message.empty() ? "" : "; ") + failed.message();
  }
  return result;
}

SolverResult refuseSolve(const std::string& solver, const Problem& problem, const SolverOptions& options,
                         const Stopwatch& stopwatch, const std::string& message) {
  return finishSolve(solver, problem, options, stopwatch, EvaluationFailure{}, {SolverStatus::kError, message, 0, {}});
}

}  // namespace kleg
