#pragma once
/// kleg-ipm: a primal-dual interior point method (in the manner of Ipopt:
/// barrier, fraction to the boundary, filter line search with second-order
/// correction, inertia correction, feasibility restoration) whose Newton
/// systems are solved along the stages of the Problem (staged_kkt.h), so
/// an iteration costs O(stages). See docs/solvers.md.

#include <Eigen/Core>

#include "kleg/solvers/solver.h"

namespace kleg {

/// A point of the method: x, the multipliers of the rows of g and of the
/// lower and upper variable bounds (≥ 0; 0 where a bound is infinite), and
/// the barrier parameter it was reached with. A solve can start from one
/// (a receding-horizon replan starts from the last plan) and hands its last
/// one back.
struct PrimalDualPoint {
  Eigen::VectorXd x;
  Eigen::VectorXd row_multipliers;    ///< y, one per row of g
  Eigen::VectorXd lower_multipliers;  ///< z_L, one per variable
  Eigen::VectorXd upper_multipliers;  ///< z_U, one per variable
  double barrier = 1e-2;              ///< μ
};

class IpmSolver : public Solver {
 public:
  std::string name() const override { return "kleg-ipm"; }
  /// From the initial guess; the result carries the last point's multipliers and barrier.
  SolverResult solve(const Problem& problem, const SolverOptions& options) const override;
  /// From `start`, its multipliers and barrier included where it has them;
  /// the result carries the last point's multipliers and barrier.
  SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const override;
  bool takesMultipliers() const override { return true; }
  /// Solves from `start` (the initial guess and the method's own first
  /// multipliers when null) and, when `end` is given, stores the last point.
  /// A start of the wrong sizes is refused as an error.
  SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const PrimalDualPoint* start,
                         PrimalDualPoint* end) const;
};

}  // namespace kleg
