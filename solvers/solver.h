#pragma once
/// One interface for every NLP solver. An adapter sees only the assembled
/// Problem (core/problem.h) and knows nothing of phases or robots; the rest
/// of kleg knows no solver library, only this header.

#include <Eigen/Core>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/problem.h"
#include "kleg/core/scenario.h"
#include "kleg/core/solution_writer.h"

namespace kleg {

/// How a solve ended (SPEC section 4).
enum class SolverStatus { kConverged, kAcceptable, kMaxIterations, kInfeasible, kDiverged, kError, kTimeLimit };

/// "converged", "acceptable", "max_iterations", ...
const char* statusName(SolverStatus status);

struct SolverOptions {
  int max_iterations = 500;
  double tolerance = 1e-6;  ///< optimality and constraint violation
  double time_limit = std::numeric_limits<double>::infinity();  ///< wall seconds
  bool limited_memory = false;  ///< quasi-Newton Hessian (Ipopt)
  bool verbose = true;          ///< one progress line per iteration on `log`
  std::ostream* log = nullptr;  ///< defaults to std::cout
};

/// One line of progress.
struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;
  double violation = 0.0;  ///< max constraint violation at the iterate
  double optimality = std::numeric_limits<double>::quiet_NaN();  ///< dual infeasibility, where known
  double seconds = 0.0;    ///< since the solve began
};

struct SolverResult {
  std::string solver;
  SolverStatus status = SolverStatus::kError;
  std::string message;     ///< the backend's own words
  int iterations = 0;
  double seconds = 0.0;    ///< wall time of the solver call
  double objective = std::numeric_limits<double>::quiet_NaN();
  double max_violation = std::numeric_limits<double>::infinity();  ///< unscaled, rows and bounds
  double evaluation_seconds = 0.0;  ///< time inside Problem evaluations
  Eigen::VectorXd x;

  bool converged() const { return status == SolverStatus::kConverged; }
  /// A solution with finite values exists (possibly not converged).
  bool usable() const;
  /// "converged after 21 iterations in 0.05 s, objective …, violation …".
  std::string brief() const;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual SolverResult solve(const Problem& problem, const SolverOptions& options) const = 0;
};

/// Known names: ipopt, nlopt-slsqp, ceres (those built in).
std::unique_ptr<Solver> makeSolver(const std::string& name);
std::vector<std::string> solverNames();
bool hasSolver(const std::string& name);

/// The rule every adapter applies last: `converged` only when the backend met
/// the tolerance and the unscaled violation is within it; otherwise a
/// backend success is `acceptable`.
SolverStatus confirmConvergence(SolverStatus backend_status, double max_violation, double tolerance);

/// The options a scenario's `solver` section asks for.
SolverOptions solverOptions(const SolverSettings& settings);
/// The result in solution.json's words.
SolveSummary solveSummary(const SolverResult& result, double setup_seconds);

}  // namespace kleg
