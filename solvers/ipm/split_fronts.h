#pragma once
/// The split form of a StagedKkt's fronts. M = H + diag(d) + Jᵀ diag(w) J
/// is the Schur complement of the quasi-definite matrix
///
///   [ H + diag(d) + J_cᵀ w_c J_c    J_sᵀ       ]
///   [ J_s                          −diag(1/w_s) ],
///
/// so M u = b is solved with it for (u, ·) = (b, 0). The rows kept (s) are
/// those with many entries: condensed, each would join all its variables in
/// one dense block (the momentum rows join every contact force of a stage).
/// Kept, the pivots they alone join fall into small groups — the forces of
/// one leg — that are eliminated first as blocks of their own; the slots
/// and the remaining pivots follow as one dense matrix, the slots with
/// negative pivots. Every pivot has the sign its kind demands exactly when M
/// is positive definite and the blocks are positive definite on their own.
/// Sized at construction; factor() and solve() do not allocate.

#include <Eigen/Core>
#include <vector>

#include "kleg/solvers/ipm/front_layout.h"

namespace kleg {

class SplitFronts {
 public:
  SplitFronts() = default;  ///< no fronts: empty()
  /// Analyses the split of every front of `layout` and keeps it where one
  /// factorization of it costs fewer than `budget` multiply-adds; else it
  /// stays empty().
  SplitFronts(const FrontLayout& layout, double budget);

  bool empty() const { return splits_.empty(); }
  /// Multiply-adds of one factorization of the split analysed.
  double operations() const { return operations_; }
  /// Multiply-adds of one solve with it.
  double solveOperations() const { return solve_operations_; }
  /// True when row r is kept as a slot.
  bool keepsRow(int r) const { return row_slot_[r] != 0; }

  /// Assembles M (as StagedKkt::factor) and factors it; false when M is
  /// not positive definite or a block is not on its own.
  bool factor(const FrontLayout& layout, const double* hessian, const double* jacobian,
              const Eigen::VectorXd& diagonal, const Eigen::VectorXd& row_weight);
  /// Solves M x = b in place, fixed variables 0, with the kept rows' c and
  /// y as StagedKkt::solve (none: c = 0, y not wanted).
  void solve(const FrontLayout& layout, Eigen::VectorXd& b, const Eigen::VectorXd* c, Eigen::VectorXd* y);

 private:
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

    bool operator==(const Block& o) const {
      return size == o.size && offset == o.offset && work == o.work && neighbours == o.neighbours &&
             update_to == o.update_to;
    }
  };
  struct Split {
    int slots = 0, rest = 0;                          ///< a, q (the handed r are the front's)
    std::vector<int> slot_rows, condensed_rows;       ///< the front's rows, kept or condensed
    std::vector<int> position_block, position_index;  ///< per front position: block (−1: dense), index in it
    std::vector<Block> blocks;
    int dense_offset = 0;  ///< of the D × (a + q) dense matrix in the storage
    int pattern = 0;       ///< the split whose index arrays (all but the rows) this one uses
    // Destinations, 2 × offset in the storage or 2 × offset + 1 in the
    // handed Schur complement: per Hessian entry, pivot, condensed-row pair,
    // slot-row entry, slot, and pair handed by the front before.
    std::vector<int> hessian_to, diagonal_to, pair_to, entry_to, slot_to, from_before;
    std::vector<double> storage;
    std::vector<double> handed_rows;  ///< scratch: the r handed rows, slots' columns negated
    Eigen::VectorXd dense_work, block_work, by_position;

    bool sharesIndexArraysWith(const Split& o) const;
  };
  class FrontAnalysis;  // the analysis of one front's split (split_fronts.cpp)
  struct Sink;          // where a destination adds to

  /// Lets splits of the same shape use one copy of their index arrays.
  void shareIndexArrays();
  void assemble(const FrontLayout& layout, int s, const Sink& add, const double* handed, const double* hessian,
                const double* jacobian, const Eigen::VectorXd& diagonal, const Eigen::VectorXd& row_weight) const;
  bool eliminateBlocks(int s, const Sink& add);
  bool eliminateDense(const FrontLayout& layout, int s, Eigen::Map<Eigen::MatrixXd>& S);
  void solveForward(const FrontLayout& layout, int s, const Eigen::VectorXd& b, const Eigen::VectorXd* c);
  void solveBackward(const FrontLayout& layout, int s, Eigen::VectorXd* y);

  std::vector<Split> splits_;
  std::vector<char> row_slot_;  // per row: kept as a slot
  // The Schur complement being built and the one handed on: r × r each.
  std::vector<double> schur_[2];
  double operations_ = 0.0;
  double solve_operations_ = 0.0;
};

}  // namespace kleg
