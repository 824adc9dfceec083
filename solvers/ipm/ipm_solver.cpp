#include "kleg/solvers/ipm/ipm_solver.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/ipm/interior_point.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {

SolverResult IpmSolver::solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint* start,
                                  StartPoint* end) const {
  Stopwatch stopwatch;
  if (const std::string invalid = options.validate(); !invalid.empty())
    return refuseSolve(name(), problem, options, stopwatch, invalid);
  if (start && (start->x.size() != problem.variableCount() || start->row_multipliers.size() != problem.constraintCount() ||
                start->lower_multipliers.size() != problem.variableCount() ||
                start->upper_multipliers.size() != problem.variableCount()))
    return refuseSolve(name(), problem, options, stopwatch, "kleg-ipm: the start point does not fit the problem");
  ProgressPrinter progress(options, name());
  EvaluationFailure failure;
  const IpmOptions ipm;
  InteriorPoint method(problem, options, ipm, progress, stopwatch, failure);
  return finishSolve(name(), problem, options, stopwatch, failure, method.run(start, end));
}

namespace {

// A start on or beyond a bound takes its multiplier there as at this slack.
constexpr double kLeastStartSlack = 1e-8;

SolverResult withMultipliers(SolverResult result, StartPoint& end, const Problem& problem) {
  if (end.x.size() == problem.variableCount()) {
    result.row_multipliers = std::move(end.row_multipliers);
    result.lower_multipliers = std::move(end.lower_multipliers);
    result.upper_multipliers = std::move(end.upper_multipliers);
    result.barrier = end.barrier;
  }
  return result;
}

}  // namespace

SolverResult IpmSolver::solve(const Problem& problem, const SolverOptions& options) const {
  StartPoint end;
  return withMultipliers(solveFrom(problem, options, nullptr, &end), end, problem);
}

SolverResult IpmSolver::solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const {
  if (const std::string mismatch = startMismatch(problem, start); !mismatch.empty())
    return refuseSolve(name(), problem, options, Stopwatch{}, "kleg-ipm: " + mismatch);
  StartPoint point;
  point.x = start.x;
  point.barrier = start.barrier > 0.0 ? start.barrier : IpmOptions().mu_init;
  if (start.hasMultipliers()) {
    point.row_multipliers = start.row_multipliers;
    point.lower_multipliers = start.lower_multipliers;
    point.upper_multipliers = start.upper_multipliers;
  } else {
    // As from the initial guess: no row multipliers, the bounds' on the
    // central path z = μ / slack.
    const Eigen::VectorXd &lower = problem.variableLower(), &upper = problem.variableUpper();
    const auto central = [&](double slack) { return point.barrier / std::max(slack, kLeastStartSlack); };
    point.row_multipliers = Eigen::VectorXd::Zero(problem.constraintCount());
    point.lower_multipliers = Eigen::VectorXd::Zero(problem.variableCount());
    point.upper_multipliers = Eigen::VectorXd::Zero(problem.variableCount());
    for (Eigen::Index j = 0; j < start.x.size(); ++j) {
      if (std::isfinite(lower[j])) point.lower_multipliers[j] = central(start.x[j] - lower[j]);
      if (std::isfinite(upper[j])) point.upper_multipliers[j] = central(upper[j] - start.x[j]);
    }
  }
  StartPoint end;
  return withMultipliers(solveFrom(problem, options, &point, &end), end, problem);
}

}  // namespace kleg
