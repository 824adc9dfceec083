#include "kleg/solvers/solver.h"

#include <cmath>
#include <cstdio>

#include "kleg/solvers/solver_registry.h"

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

bool SolverResult::usable() const { return x.size() > 0 && x.allFinite(); }

std::string SolverResult::brief() const {
  char text[256];
  std::snprintf(text, sizeof text, "%s: %s after %d iterations in %.3f s, objective %.10g, max violation %.3e",
                solver.c_str(), statusName(status), iterations, seconds, objective, max_violation);
  return text;
}

SolverStatus confirmConvergence(SolverStatus backend_status, double max_violation, double tolerance) {
  if (backend_status != SolverStatus::kConverged) return backend_status;
  return max_violation <= tolerance ? SolverStatus::kConverged : SolverStatus::kAcceptable;
}

SolverOptions solverOptions(const SolverSettings& settings) {
  SolverOptions options;
  options.max_iterations = settings.max_iterations;
  options.tolerance = settings.tolerance;
  options.time_limit = settings.time_limit;
  options.limited_memory = settings.limited_memory;
  options.verbose = settings.verbose;
  return options;
}

SolveSummary solveSummary(const SolverResult& result, double setup_seconds) {
  SolveSummary s;
  s.solver = result.solver;
  s.status = statusName(result.status);
  s.converged = result.converged();
  s.message = result.message;
  s.iterations = result.iterations;
  s.solve_seconds = result.seconds;
  s.setup_seconds = setup_seconds;
  s.objective = result.objective;
  s.max_violation = result.max_violation;
  return s;
}

std::unique_ptr<Solver> makeSolver(const std::string& name) { return SolverRegistry::instance().create(name); }
std::vector<std::string> solverNames() { return SolverRegistry::instance().names(); }
bool hasSolver(const std::string& name) { return SolverRegistry::instance().has(name); }

}  // namespace kleg
