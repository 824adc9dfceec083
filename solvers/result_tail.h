#pragma once
/// The end every solve shares, whatever the backend: the figures are the
/// Problem's own at the returned point, `converged` is confirmed against the
/// tolerance, and a failed evaluation makes the result `error`.

#include <string>

#include <Eigen/Core>

#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/solver.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {

/// How the backend ended, in kleg's terms.
struct BackendEnd {
  SolverStatus status = SolverStatus::kError;
  std::string message;  ///< the backend's own words
  int iterations = 0;
  Eigen::VectorXd x;    ///< the point to report; empty: the initial guess
};

/// The result of `solver`: `end` with the wall and evaluation time of
/// `stopwatch`, the objective and max violation of `problem` at x, and the
/// status after confirmConvergence. After a failed evaluation (recorded in
/// `failure` or met here at x) the status is `error` and the message ends
/// with what failed.
SolverResult finishSolve(const std::string& solver, const Problem& problem, const SolverOptions& options,
                         const Stopwatch& stopwatch, const EvaluationFailure& failure, BackendEnd end);

/// The result of a solve that did not start: status `error` with `message`
/// at the initial guess.
SolverResult refuseSolve(const std::string& solver, const Problem& problem, const SolverOptions& options,
                         const Stopwatch& stopwatch, const std::string& message);

}  // namespace kleg
