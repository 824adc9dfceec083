#pragma once
/// NLopt's SLSQP (NLOPT_LD_SLSQP): sequential quadratic programming with a
/// dense BFGS Hessian and dense constraint Jacobians, analytic gradients.
/// Meant for small horizons: each major iteration solves a dense least-squares
/// QP in O((m + n)·n²), so problems beyond the dense limits below are refused
/// with status `error` instead of running for hours. NLopt stays in the .cpp.

#include "kleg/solvers/solver.h"

namespace kleg {

class NloptSlsqpSolver : public Solver {
 public:
  /// Largest decision vector SLSQP is asked to handle (its BFGS matrix is n×n).
  static constexpr int kMaxVariables = 3000;
  /// Largest dense constraint Jacobian, rows × n entries (8 bytes each, held
  /// twice: once by kleg, once transposed inside SLSQP).
  static constexpr double kMaxJacobianEntries = 2.5e7;

  std::string name() const override { return "nlopt-slsqp"; }
  /// `iterations` counts SLSQP major iterations (one gradient evaluation
  /// each, after the first at x0); line-search evaluations are not counted.
  /// `max_iterations` bounds those major iterations.
  SolverResult solve(const Problem& problem, const SolverOptions& options) const override;
};

}  // namespace kleg
