#pragma once
/// One interface for every NLP solver. An adapter sees only the assembled
/// Problem (core/nlp/problem.h) and the solve record (core/solve/); it
/// knows nothing of phases or robots, and the rest of kleg knows no solver
/// library, only this header.

#include <limits>
#include <memory>
#include <string>
#include <utility>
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

/// Where a solve starts: x and, for the solvers that take them
/// (Solver::takesMultipliers), the multipliers of the Lagrangian
/// f + yᵀg − z_Lᵀ(x − x_l) − z_Uᵀ(x_u − x): one per row of g and, ≥ 0, one
/// per variable for each bound (0 where the bound is infinite). Empty
/// multipliers: the solver's own first ones. A receding-horizon replan
/// starts from the last solution shifted by one tick (SolverResult carries
/// the multipliers it ended with).
struct StartPoint {
  Eigen::VectorXd x;
  Eigen::VectorXd row_multipliers;    ///< y
  Eigen::VectorXd lower_multipliers;  ///< z_L
  Eigen::VectorXd upper_multipliers;  ///< z_U
  double barrier = 0.0;               ///< μ to resume an interior point method at; 0: its own first one

  bool hasMultipliers() const { return row_multipliers.size() > 0; }
};

/// A backend setting (SolverOptions::backend_settings) an adapter refuses.
struct RefusedSetting {
  RefusedSetting() = default;
  RefusedSetting(int refused, std::string reason, std::vector<std::string> keys = {})
      : index(refused), why(std::move(reason)), known(std::move(keys)) {}

  int index = -1;   ///< into backend_settings; −1: none refused
  std::string why;  ///< "must be in (0, 1)"
  std::vector<std::string> known;  ///< for an unknown key: the section's keys, for a suggestion
};

/// What an adapter keeps of one Problem's patterns for its solves, made
/// ahead of them by Solver::prepare (kleg-ipm: the analysis of its Newton
/// system's fronts). A receding-horizon replanner makes one per window
/// shape before its loop, so that no tick analyses a pattern.
class SolverWorkspace {
 public:
  virtual ~SolverWorkspace() = default;
};

/// An adapter; solver_registry.h makes them by name. solve() refuses options
/// that do not validate (status error, validate()'s message), stops its
/// backend on the first failed evaluation (status error, the failure in the
/// message), and reports the Problem's own figures at the returned x.
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// From the Problem's initial guess.
  virtual SolverResult solve(const Problem& problem, const SolverOptions& options) const = 0;
  /// From `start`: its x instead of the initial guess and, where the solver
  /// takes them, its multipliers. A start whose sizes do not fit the Problem
  /// is refused (status error).
  virtual SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const = 0;
  /// What solves of `problem`, or of any Problem of its patterns, would
  /// work out first: null where the adapter keeps nothing between solves.
  virtual std::unique_ptr<SolverWorkspace> prepare(const Problem& /*problem*/) const { return nullptr; }
  /// solveFrom with the `workspace` prepare() made for a Problem of these
  /// patterns (or null); the solve may change what it holds, never its patterns.
  virtual SolverResult solvePrepared(const Problem& problem, const SolverOptions& options, const StartPoint& start,
                                     SolverWorkspace* /*workspace*/) const {
    return solveFrom(problem, options, start);
  }
  /// Whether solveFrom uses the multipliers of its start (else x only).
  virtual bool takesMultipliers() const { return false; }
  /// The first backend setting of `options` this adapter does not take, so
  /// that the command line refuses it before anything runs. The default
  /// reads no section and refuses every setting; an adapter that reads one
  /// checks its keys and values.
  virtual RefusedSetting checkOptions(const SolverOptions& options) const;
};

/// The refusal of setting `index` by an adapter that reads no section `setting.section`.
RefusedSetting foreignSetting(const std::string& solver, const SolverOptions& options, int index);

/// Empty when `start` fits `problem` (x of n values; the multipliers empty,
/// or of m, n and n values); else why not, for refuseSolve.
std::string startMismatch(const Problem& problem, const StartPoint& start);

}  // namespace kleg
