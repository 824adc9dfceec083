#pragma once
/// Ipopt (interior point, MUMPS) with the sparse Jacobian and, by default,
/// the exact sparse Hessian of the Lagrangian; limited-memory BFGS on request.
/// Ipopt itself stays in the .cpp.

#include "kleg/solvers/solver.h"

namespace kleg {

class IpoptSolver : public Solver {
 public:
  std::string name() const override { return "ipopt"; }
  SolverResult solve(const Problem& problem, const SolverOptions& options) const override;
  /// From `start`; with its multipliers, Ipopt's warm_start_init_point at
  /// the start's barrier. The result carries the multipliers it ended with.
  SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const override;
  bool takesMultipliers() const override { return true; }
};

}  // namespace kleg
