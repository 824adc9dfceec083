#pragma once
/// How a solve ended: the one status every solver reports.

namespace kleg {

enum class SolverStatus { kConverged, kAcceptable, kMaxIterations, kInfeasible, kDiverged, kError, kTimeLimit };

/// "converged", "acceptable", "max_iterations", "infeasible", "diverged", "error", "time_limit".
const char* statusName(SolverStatus status);

/// The rule every adapter applies last: `converged` only when the backend met
/// the tolerance and the unscaled violation is within it; otherwise a
/// backend success is `acceptable`.
SolverStatus confirmConvergence(SolverStatus backend_status, double max_violation, double tolerance);

}  // namespace kleg
