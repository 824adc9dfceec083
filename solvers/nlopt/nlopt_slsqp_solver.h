#pragma once
/// NLopt's SLSQP (NLOPT_LD_SLSQP): sequential quadratic programming with a
/// dense BFGS Hessian and dense constraint Jacobians, analytic gradients.
/// Meant for small horizons: each major iteration solves a dense
/// least-squares QP whose cost grows steeply with n, so problems beyond the
/// dense limits below are refused with status `error` instead of running for
/// hours. SLSQP works on x scaled by the square root of the objective's
/// curvature, which brings a gait to Ipopt's optimum in a handful of major
/// iterations instead of hundreds. NLopt stays in the .cpp.

#include "kleg/solvers/primal_start_solver.h"

namespace kleg {

class NloptSlsqpSolver : public PrimalStartSolver {
 public:
  /// Largest decision vector SLSQP is asked to handle. Its CPU time per major
  /// iteration grows faster than n⁴ on kleg plans (measured: 0.03 s at
  /// n = 207, 0.24 s at n = 381, 6.4 s at n = 729), so n = 1000 costs about
  /// half a minute per iteration and n = 2000 about a quarter of an hour.
  static constexpr int kMaxVariables = 1000;
  /// Largest dense constraint Jacobian, (equality rows + inequality sides) × n
  /// entries: 8 bytes each, held by kleg and again, transposed, inside SLSQP.
  static constexpr double kMaxJacobianEntries = 5e6;

  std::string name() const override { return "nlopt-slsqp"; }

 protected:
  /// `iterations` counts SLSQP major iterations (one gradient evaluation
  /// each, after the first at x0); line-search evaluations are not counted.
  /// `max_iterations` bounds those major iterations. A stop that NLopt calls
  /// a success is `converged` only within the tolerance, `acceptable` within
  /// max(tolerance, kAcceptableViolation) and `infeasible` beyond (NLopt can
  /// report a stalled objective at a point that violates the rows).
  SolverResult solveAt(const Problem& problem, const SolverOptions& options,
                       const Eigen::VectorXd& guess) const override;

 private:
  static constexpr double kAcceptableViolation = 1e-5;  ///< constraint units
};

}  // namespace kleg
