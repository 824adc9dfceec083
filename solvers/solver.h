#pragma once
/// One interface for every NLP solver. An adapter sees only the assembled
/// Problem (core/nlp/problem.h) and the solve record (core/solve/); it
/// knows nothing of phases or robots, and the rest of kleg knows no solver
/// library, only this header.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/solve/solver_options.h"
#include "kleg/core/solve/solver_result.h"

namespace kleg {

/// One line of progress.
struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;
  double violation = 0.0;  ///< max constraint violation at the iterate
  double optimality = std::numeric_limits<double>::quiet_NaN();  ///< dual infeasibility, where known
  double seconds = 0.0;    ///< since the solve began
};

/// An adapter; solver_registry.h makes them by name. solve() refuses options
/// that do not validate (status error, validate()'s message), stops its
/// backend on the first failed evaluation (status error, the failure in the
/// message), and reports the Problem's own figures at the returned x.
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual SolverResult solve(const Problem& problem, const SolverOptions& options) const = 0;
};

}  // namespace kleg
