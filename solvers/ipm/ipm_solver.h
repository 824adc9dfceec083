#pragma once
/// kleg-ipm: a primal-dual interior point method (in the manner of Ipopt:
/// barrier, fraction to the boundary, filter line search with second-order
/// correction, inertia correction, feasibility restoration) whose Newton
/// systems are solved along the stages of the Problem (staged_kkt.h), so
/// an iteration costs O(stages). See docs/solvers.md.

#include "kleg/solvers/solver.h"

namespace kleg {

class StagedKkt;

class IpmSolver : public Solver {
 public:
  std::string name() const override { return "kleg-ipm"; }
  /// From the initial guess; the result carries the last point's multipliers and barrier.
  SolverResult solve(const Problem& problem, const SolverOptions& options) const override;
  /// From `start`, its multipliers and barrier included where it has them;
  /// the result carries the last point's multipliers and barrier.
  SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const override;
  bool takesMultipliers() const override { return true; }
  /// The analysis of the Newton system's fronts (kkt_cache.h) of `problem`.
  std::unique_ptr<SolverWorkspace> prepare(const Problem& problem) const override;
  /// solveFrom with the fronts of `workspace`, analysed by prepare().
  SolverResult solvePrepared(const Problem& problem, const SolverOptions& options, const StartPoint& start,
                             SolverWorkspace* workspace) const override;
  /// Takes the settings of the section `ipm` (IpmOptions' fields by name),
  /// refusing unknown keys, bad values and any other section.
  RefusedSetting checkOptions(const SolverOptions& options) const override;
  /// Solves from `start` (the initial guess and the method's own first
  /// multipliers when null), which must bring all its multipliers, and, when
  /// `end` is given, stores the last point, its barrier included, with the
  /// analysis `prepared` of the Problem's fronts where given and fitting. A
  /// start of the wrong sizes is refused as an error. `warm`: its
  /// multipliers are a solve's, not made for it, and it is pushed inside
  /// its bounds by warm_start_bound_push (IpmOptions) only.
  SolverResult solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint* start,
                         StartPoint* end, StagedKkt* prepared = nullptr, bool warm = false) const;

 private:
  /// solveFrom of a StartPoint, its missing multipliers made, with `prepared` as above.
  SolverResult solveFromPoint(const Problem& problem, const SolverOptions& options, const StartPoint& start,
                              StagedKkt* prepared) const;
};

}  // namespace kleg
