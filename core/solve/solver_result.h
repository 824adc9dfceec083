#pragma once
/// The one record of a solve, whatever the solver: how it ended, what it
/// cost, and the solution. solution.json writes it as it is.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "kleg/core/solve/linear_algebra_count.h"
#include "kleg/core/solve/solver_status.h"

namespace kleg {

struct SolverResult {
  std::string solver;      ///< the adapter's registered name
  SolverStatus status = SolverStatus::kError;
  std::string message;     ///< the backend's own words
  int iterations = 0;
  double seconds = 0.0;    ///< wall time of the solver call
  double objective = std::numeric_limits<double>::quiet_NaN();
  double max_violation = std::numeric_limits<double>::infinity();  ///< unscaled, rows and bounds
  double evaluation_seconds = 0.0;  ///< time inside Problem evaluations
  Eigen::VectorXd x;
  /// The multipliers at x, for the solvers that have them (else empty), as
  /// a StartPoint takes them (solvers/solver.h): of the rows of g, of the
  /// lower and of the upper variable bounds; and the barrier μ of an
  /// interior point method at the end (0 otherwise).
  Eigen::VectorXd row_multipliers, lower_multipliers, upper_multipliers;
  double barrier = 0.0;
  LinearAlgebraCount linear_algebra;  ///< kleg-ipm's factorizations and solves; zero for the other solvers

  bool converged() const { return status == SolverStatus::kConverged; }
  /// A solution with finite values exists (possibly not converged).
  bool usable() const;
  /// One line: "ipopt: converged after 5 iterations in 0.065 s, objective …, max violation …".
  std::string brief() const;
  /// Several lines: every field, the share of time in kleg's evaluations, the message.
  std::string fullReport() const;
};

}  // namespace kleg
