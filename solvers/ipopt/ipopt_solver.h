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
};

}  // namespace kleg
