#include "kleg/solvers/ipm/ipm_solver.h"

#include <string>

#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/ipm/interior_point.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {

SolverResult IpmSolver::solveFrom(const Problem& problem, const SolverOptions& options, const PrimalDualPoint* start,
                                  PrimalDualPoint* end) const {
  Stopwatch stopwatch;
  if (const std::string invalid = options.validate(); !invalid.empty())
    return refuseSolve(name(), problem, options, stopwatch, invalid);
  if (start && (start->x.size() != problem.variableCount() || start->row_multipliers.size() != problem.constraintCount() ||
                start->lower_multipliers.size() != problem.variableCount() ||
                start->upper_multipliers.size() != problem.variableCount()))
    return refuseSolve(name(), problem, options, stopwatch, "kleg-ipm: the start point does not fit the problem");
  ProgressPrinter progress(options, name());
  EvaluationFailure failure;
  InteriorPoint method(problem, options, progress, stopwatch, failure);
  return finishSolve(name(), problem, options, stopwatch, failure, method.run(start, end));
}

}  // namespace kleg
