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
#include "kleg/solvers/ipm/front_layout.h"

namespace kleg {

/// Which form the fronts take: the condensed one, the split one
/// (staged_kkt_split.cpp), or the one of fewer operations.
enum class FrontForm { kCheapest, kCondensed, kSplit };

class StagedKkt {
 public:
  /// Analyses the patterns of `problem`; variables with fixed[j] stay out.
  StagedKkt(const Problem& problem, const std::vector<char>& fixed, FrontForm form = FrontForm::kCheapest);

  /// Assembles M from Hessian values (the Problem's pattern), Jacobian
  /// values, the diagonal d (per variable) and the row weights w (per row,
  /// 0 leaves the row out), and factors it. False when M is not positive
  /// definite: the Newton matrix has the wrong inertia.
  bool factor(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
              const Eigen::VectorXd& row_weight);

  /// Solves M x = b in place; fixed variables get 0.
  void solve(Eigen::VectorXd& b);
  /// The same for M x = b + Jᵀ diag(w) c with, where the fronts were split,
  /// the kept rows' part of Jᵀ diag(w) c left out of b: each kept row r then
  /// takes c[r] and gives y[r] = w_r (J_r x − c_r), which its slot holds
  /// exactly, where J x would carry the slot's rounding times w_r. Rows not
  /// kept are left to the caller in both.
  void solve(Eigen::VectorXd& b, const Eigen::VectorXd& c, Eigen::VectorXd& y);
  /// True when row r is kept as a slot by the fronts of the last factor().
  bool keepsRow(int r) const { return split_factored_ && row_slot_[r] != 0; }

  int frontCount() const { return static_cast<int>(layout_.fronts.size()); }
  /// The widest front (pivots + handed on), a measure of the cost per stage.
  int widestFront() const;
  /// Variables coupling several stages after the analysis.
  int couplingCount() const { return layout_.coupling_count; }
  /// True when the fronts are split (staged_kkt_split.cpp): their dense rows
  /// kept as multiplier slots, small groups of pivots eliminated first.
  bool splitsFronts() const { return !splits_.empty(); }
  /// True when the last factor() succeeded on the split fronts, false when
  /// it fell back to the condensed ones.
  bool factoredSplit() const { return split_factored_; }
  /// True when it was analysed for the patterns, stages and fixed variables
  /// of `problem` as they are now: it serves that Problem as is.
  bool madeFor(const Problem& problem, const std::vector<char>& fixed) const;

 private:
  /// A condensed front's values: [L; W] after factoring (S lives in a scratch).
  struct Front {
    /// Where each lower-triangle entry of the Schur complement handed to
    /// this front lands: offset into [K | S] (≥ K's size: into S), pairs in
    /// the column-major order of the handed r × r block.
    std::vector<int> from_before;
    Eigen::MatrixXd matrix;  ///< (p + r) × p
    Eigen::VectorXd work;
  };

  /// Front s split: the rows with many entries stay as multiplier slots
  /// (the quasi-definite KKT rows [J, −1/w]), the groups of at most a few
  /// pivots that only those rows join to others are eliminated first as
  /// blocks of their own, then the slots (negative pivots) and the rest of
  /// the pivots as one dense matrix, D = slots + rest + handed wide.
  struct Block {
    int size = 0;                 ///< c: its pivots
    std::vector<int> neighbours;  ///< dense index of each of the nb positions it updates
    std::vector<int> update_to;   ///< destination of each lower-triangle pair of neighbours, column by column
    int offset = 0;               ///< of its (c + nb) × c matrix [L; W] in the storage
    int work = 0;                 ///< of its c values in block_work
  };
  struct Split {
    int slots = 0, rest = 0;                            ///< a, q (the handed r are the front's)
    std::vector<int> slot_rows, condensed_rows;         ///< the front's rows, kept or condensed
    std::vector<int> position_block, position_index;    ///< per front position: block (−1: dense), index in it
    std::vector<Block> blocks;
    int dense_offset = 0;                               ///< of the D × (a + q) dense matrix in the storage
    int pattern = 0;                                    ///< the split whose index arrays (all but the rows) this one uses
    // Destinations, 2 × offset in the storage or 2 × offset + 1 in the
    // handed Schur complement: per Hessian entry, pivot, condensed-row pair,
    // slot-row entry, slot, and pair handed by the front before.
    std::vector<int> hessian_to, diagonal_to, pair_to, entry_to, slot_to, from_before;
    std::vector<double> storage;
    std::vector<double> handed_rows;                    ///< scratch: the r handed rows, slots' columns negated
    Eigen::VectorXd dense_work, block_work, by_position;
  };
  void sizeCondensedFronts();
  void placeCondensedValues();
  void analyseSplit(FrontForm form);
  /// Lets splits of the same shape use one copy of their index arrays.
  void shareIndexArrays();
  bool factorSplit(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                   const Eigen::VectorXd& row_weight);
  bool factorCondensed(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                       const Eigen::VectorXd& row_weight);
  void solveSplit(Eigen::VectorXd& b, const Eigen::VectorXd* c, Eigen::VectorXd* y);
  void solveCondensed(Eigen::VectorXd& b);

  FrontLayout layout_;
  std::vector<Front> fronts_;  // the condensed values of layout_.fronts
  std::vector<Split> splits_;  // empty: the condensed fronts only
  bool split_factored_ = false;
  std::vector<char> row_slot_;  // per row: kept as a slot by the split fronts
  // Per e of layout_.hessian_by_front: column-major offset in its front's
  // (p + r)² matrix [K | S], K its first p columns, S the r × r rest.
  std::vector<int> hessian_offset_;
  std::vector<double> row_values_;  // scratch: w J of one row, by e
  // The Schur complement being built and the one handed on: r × r each.
  std::vector<double> schur_[2];
  // What the analysis was made for, compared by madeFor().
  SparsityPattern jacobian_pattern_, hessian_pattern_;
  StageMap stage_map_;
  std::vector<char> fixed_;
  int constraint_count_ = 0;
  int variable_count_ = 0;
};

}  // namespace kleg
