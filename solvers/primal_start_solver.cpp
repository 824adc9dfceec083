#include "kleg/solvers/primal_start_solver.h"

#include <string>

#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {

SolverResult PrimalStartSolver::solveFrom(const Problem& problem, const SolverOptions& options,
                                          const StartPoint& start) const {
  if (const std::string mismatch = startMismatch(problem, start); !mismatch.empty())
    return refuseSolve(name(), problem, options, Stopwatch{}, mismatch);
  return solveAt(problem, options, start.x);
}

}  // namespace kleg
