#pragma once
/// The adapters whose backends start from x alone: solve() starts at the
/// Problem's initial guess, solveFrom() at the start's x once its sizes are
/// checked, and both are one solveAt().

#include <Eigen/Core>

#include "kleg/solvers/solver.h"

namespace kleg {

class PrimalStartSolver : public Solver {
 public:
  SolverResult solve(const Problem& problem, const SolverOptions& options) const final {
    return solveAt(problem, options, problem.initialGuess());
  }
  /// From start.x; the multipliers of the start are not taken.
  SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const final;

 protected:
  /// The solve from `guess`.
  virtual SolverResult solveAt(const Problem& problem, const SolverOptions& options,
                               const Eigen::VectorXd& guess) const = 0;
};

}  // namespace kleg
