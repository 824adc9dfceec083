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

#include <Eigen/Core>
#include <vector>

#include "kleg/core/nlp/problem.h"

namespace kleg {

class StagedKkt {
 public:
  /// Analyses the patterns of `problem`; variables with fixed[j] stay out.
  StagedKkt(const Problem& problem, const std::vector<char>& fixed);

  /// Assembles M from Hessian values (the Problem's pattern), Jacobian
  /// values, the diagonal d (per variable) and the row weights w (per row,
  /// 0 leaves the row out), and factors it. False when M is not positive
  /// definite: the Newton matrix has the wrong inertia.
  bool factor(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
              const Eigen::VectorXd& row_weight);

  /// Solves M x = b in place; fixed variables get 0.
  void solve(Eigen::VectorXd& b);

  int frontCount() const { return static_cast<int>(fronts_.size()); }
  /// The widest front (pivots + handed on), a measure of the cost per stage.
  int widestFront() const;
  /// Variables coupling several stages after the analysis.
  int couplingCount() const { return coupling_count_; }
  /// True when it was analysed for the patterns, stages and fixed variables
  /// of `problem` as they are now: it serves that Problem as is.
  bool madeFor(const Problem& problem, const std::vector<char>& fixed) const;

 private:
  struct Front {
    int pivots = 0;                 ///< p: eliminated here
    int handed = 0;                 ///< r: handed to the next front
    std::vector<int> variables;     ///< global index of each of the p + r positions
    std::vector<int> next;          ///< position in the next front of each handed position
    /// Where each lower-triangle entry of the Schur complement handed to
    /// this front lands: offset into [K | S] (≥ K's size: into S), pairs in
    /// the column-major order of the handed r × r block.
    std::vector<int> from_before;
    Eigen::MatrixXd matrix;         ///< (p + r) × p: [L; W] after factoring (S lives in a scratch)
    Eigen::VectorXd work;
  };

  std::vector<Front> fronts_;
  // Destinations of the assembly: front and column-major offset in its
  // (p + r)² matrix [K | S], K its first p columns, S the r × r rest.
  std::vector<int> hessian_front_, hessian_offset_;  // per Hessian entry; −1: left out
  std::vector<int> row_start_, row_entry_;           // Jacobian entries of row r: row_entry_[row_start_[r] ...]
  std::vector<int> row_front_;                       // per row; −1: touches no free variable
  std::vector<int> entry_position_;                  // per Jacobian entry: position in its row's front; −1: fixed
  std::vector<int> row_position_;                    // entry_position_ of row_entry_[e], by e
  std::vector<double> row_values_;                   // scratch: w J of one row, by e
  std::vector<int> pivot_front_, pivot_position_;    // per variable; −1: fixed
  // Rows and Hessian entries in the order of their fronts: front s holds
  // rows_by_front_[front_rows_[s] ...], hessian_by_front_[front_hessian_[s] ...].
  std::vector<int> rows_by_front_, front_rows_, hessian_by_front_, front_hessian_;
  // The Schur complement being built and the one handed on: r × r each.
  std::vector<double> schur_[2];
  // What the analysis was made for, compared by madeFor().
  SparsityPattern jacobian_pattern_, hessian_pattern_;
  StageMap stage_map_;
  std::vector<char> fixed_;
  int constraint_count_ = 0;
  int variable_count_ = 0;
  int coupling_count_ = 0;
};

}  // namespace kleg
