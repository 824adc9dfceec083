#include "kleg/core/solve/solver_status.h"

namespace kleg {

const char* statusName(SolverStatus status) {
  switch (status) {
    case SolverStatus::kConverged: return "converged";
    case SolverStatus::kAcceptable: return "acceptable";
    case SolverStatus::kMaxIterations: return "max_iterations";
    case SolverStatus::kInfeasible: return "infeasible";
    case SolverStatus::kDiverged: return "diverged";
    case SolverStatus::kError: return "error";
    case SolverStatus::kTimeLimit: return "time_limit";
  }
  return "error";
}

SolverStatus confirmConvergence(SolverStatus backend_status, double max_violation, double tolerance) {
  if (backend_status != SolverStatus::kConverged) return backend_status;
  return max_violation <= tolerance ? SolverStatus::kConverged : SolverStatus::kAcceptable;
}

}  // namespace kleg
