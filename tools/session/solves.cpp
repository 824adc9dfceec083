#include "kleg/tools/session/solves.h"

#include "kleg/core/output/warm_start.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg::session {

Solves solvePrepared(PreparedProblem& prepared, const std::string& solver, const SolverOptions& options,
                     const std::function<void(SolverOptions&)>& before_final) {
  Solves solves;
  if (prepared.relaxed) {
    solves.relaxed = makeSolver(solver)->solve(prepared.relaxed->problem, options);
    // The plain guess is the relaxation's own: an unusable relaxed solution
    // (NaN, say) starts the problem from that.
    Problem& problem = prepared.problem->problem;
    const PlanningProblem& relaxed = *prepared.relaxed;
    Eigen::VectorXd guess = problem.initialGuess();
    if (solves.relaxed->usable()) guess = warmStartGuess(relaxed, solves.relaxed->x, *prepared.problem);
    else guess = warmStartGuess(relaxed, relaxed.problem.initialGuess(), *prepared.problem);
    problem.setInitialGuess(guess);
  }
  SolverOptions final_options = options;
  if (before_final) before_final(final_options);
  solves.result = makeSolver(solver)->solve(prepared.problem->problem, final_options);
  return solves;
}

}  // namespace kleg::session
