#pragma once
/// The condensed Newton matrix of the interior point method,
///
///   M = H + diag(d) + Jᵀ diag(w) J,
///
/// over the free variables (H the Hessian of the Lagrangian, d the barrier
/// and regularization diagonal, w the inverse of the dual regularization of
/// each row), factored along the stages of the Problem's StageMap as a chain
/// of dense fronts. Front s pivots on the variables of stage s and on the
/// coupling variables (footholds) that no later stage touches; what it does
/// not pivot on — the variables of stage s + 1 it touches and the coupling variables
/// still in use — it hands to front s + 1 as a Schur complement. The fronts'
/// sizes depend on the number of legs and of footholds in use at once, not
/// on the number of stages, so one factorization costs O(stages).
///
/// A row or Hessian entry that joins stages further apart than neighbours
/// makes its variables of the earlier stages coupling variables, and a
/// variable with no stage couples every stage it touches: the chain stays
/// exact for any problem, it only grows wider. Everything is sized at
/// construction; factor() and solve() do not allocate.
///
/// The diagonal columns (diagonal_columns.h) stay out of the fronts: the
/// caller condenses each into its row's weight and recovers it after the
/// solve.
///
/// The parts: the analysis of the stages into the fronts' layout
/// (stage_analysis.h), and the two forms of the fronts over it, condensed
/// (condensed_fronts.h) and split (split_fronts.h); this class picks the
/// form and falls back from the split fronts to the condensed ones.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/solvers/ipm/condensed_fronts.h"
#include "kleg/solvers/ipm/diagonal_columns.h"
#include "kleg/solvers/ipm/front_layout.h"
#include "kleg/solvers/ipm/jacobian_order.h"
#include "kleg/solvers/ipm/split_fronts.h"

namespace kleg {

/// Which form the fronts take: the condensed one, the split one
/// (split_fronts.h), or the one of fewer operations.
enum class FrontForm { kCheapest, kCondensed, kSplit };

class StagedKkt {
 public:
  /// Analyses the patterns of `problem`; variables with fixed[j] and the
  /// diagonal columns stay out.
  StagedKkt(const Problem& problem, const std::vector<char>& fixed, FrontForm form = FrontForm::kCheapest);

  /// Assembles M from Hessian values (the Problem's pattern), Jacobian
  /// values, the diagonal d (per variable) and the row weights w (per row,
  /// 0 leaves the row out), and factors it. False when M is not positive
  /// definite: the Newton matrix has the wrong inertia.
  bool factor(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
              const Eigen::VectorXd& row_weight);

  /// Solves M x = b in place; fixed variables and diagonal columns get 0.
  void solve(Eigen::VectorXd& b);
  /// The same for M x = b + Jᵀ diag(w) c with, where the fronts were split,
  /// the kept rows' part of Jᵀ diag(w) c left out of b: each kept row r then
  /// takes c[r] and gives y[r] = w_r (J_r x − c_r), which its slot holds
  /// exactly, where J x would carry the slot's rounding times w_r. Rows not
  /// kept are left to the caller in both.
  void solve(Eigen::VectorXd& b, const Eigen::VectorXd& c, Eigen::VectorXd& y);
  /// True when row r is kept as a slot by the fronts of the last factor().
  bool keepsRow(int r) const { return split_factored_ && split_.keepsRow(r); }

  /// Multiply-adds of the last factor() that succeeded (of the form it
  /// took), and of one solve with it.
  double factorOperations() const { return split_factored_ ? split_.operations() : condensed_.operations(); }
  double solveOperations() const { return split_factored_ ? split_.solveOperations() : condensed_.solveOperations(); }

  /// The columns left out of the fronts for the caller to condense.
  const std::vector<DiagonalColumn>& diagonalColumns() const { return diagonal_columns_; }
  /// The order of J's entries (of every free column) for the products with J and Jᵀ.
  const JacobianOrder& jacobianOrder() const { return jacobian_order_; }

  int frontCount() const { return static_cast<int>(layout_.fronts.size()); }
  /// About the memory it holds [bytes]: each front's (p + r) × p values
  /// and its Schur complement's r × r destinations, twice where the fronts
  /// are split too, and the patterns and index arrays it keeps.
  std::size_t bytes() const;
  /// The widest front (pivots + handed on), a measure of the cost per stage.
  int widestFront() const;
  /// Variables coupling several stages after the analysis.
  int couplingCount() const { return layout_.coupling_count; }
  /// True when the fronts are split (split_fronts.h): their dense rows
  /// kept as multiplier slots, small groups of pivots eliminated first.
  bool splitsFronts() const { return !split_.empty(); }
  /// True when the last factor() succeeded on the split fronts, false when
  /// it fell back to the condensed ones.
  bool factoredSplit() const { return split_factored_; }
  /// True when it was analysed for the patterns, stages and fixed variables
  /// of `problem` as they are now: it serves that Problem as is.
  bool madeFor(const Problem& problem, const std::vector<char>& fixed) const;

 private:
  std::vector<DiagonalColumn> diagonal_columns_;
  FrontLayout layout_;
  CondensedFronts condensed_;  // always: it decides where the split's blocks are not definite
  SplitFronts split_;          // empty: the condensed fronts only
  bool split_factored_ = false;
  JacobianOrder jacobian_order_;
  // What the analysis was made for, compared by madeFor().
  SparsityPattern jacobian_pattern_, hessian_pattern_;
  StageMap stage_map_;
  std::vector<char> fixed_;
  std::vector<char> bounded_;  // per variable: a finite bound, which makes a column diagonal
  int constraint_count_ = 0;
  int variable_count_ = 0;
};

}  // namespace kleg
