#pragma once
/// The condensed form of a StagedKkt's fronts: front s assembles its part
/// of M = H + diag(d) + Jᵀ diag(w) J and the Schur complement front s − 1
/// handed on into one dense (p + r)² matrix,
///
///   [ A  Bᵀ ]      L = chol(A),  W = B L⁻ᵀ,
///   [ B  S  ]      S − W Wᵀ handed to front s + 1,
///
/// and keeps [L; W] for the solves. Sized at construction; factor() and
/// solve() do not allocate.

#include <Eigen/Core>
#include <vector>

#include "kleg/solvers/ipm/front_kernels.h"
#include "kleg/solvers/ipm/front_layout.h"

namespace kleg {

class CondensedFronts {
 public:
  CondensedFronts() = default;
  explicit CondensedFronts(const FrontLayout& layout);

  /// Assembles M (as StagedKkt::factor) and factors it; false when M is
  /// not positive definite.
  bool factor(const FrontLayout& layout, const double* hessian, const double* jacobian,
              const Eigen::VectorXd& diagonal, const Eigen::VectorXd& row_weight);
  /// Solves M x = b in place; fixed variables get 0.
  void solve(const FrontLayout& layout, Eigen::VectorXd& b);
  /// Multiply-adds of one factorization.
  double operations() const { return operations_; }
  /// Multiply-adds of one solve.
  double solveOperations() const { return solve_operations_; }

 private:
  /// Front s's values: K = [A; B], its first p columns, after factoring
  /// [L; W]; the r × r S lives in a scratch.
  struct Front {
    /// Where each lower-triangle entry of the Schur complement handed to
    /// this front lands: offset into [K | S] (≥ K's size: into S), pairs in
    /// the column-major order of the handed r × r block.
    std::vector<int> from_before;
    Eigen::MatrixXd matrix;  ///< (p + r) × p
    Eigen::VectorXd work;
    /// The loops of front_kernels.h for its widths; none (null) for a front
    /// wide enough for Eigen's blocked kernels.
    front_kernels::Kernels kernels{};
  };
  void placeValues(const FrontLayout& layout);
  void assemble(const FrontLayout& layout, int s, Eigen::Map<Eigen::MatrixXd>& S, const double* handed,
                const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                const Eigen::VectorXd& row_weight);
  bool eliminate(const FrontLayout& layout, int s, Eigen::Map<Eigen::MatrixXd>& S);

  /// A row front s assembles: its weight's index and its entries at
  /// entry_[begin ...], by rising position. The rows are stored in the
  /// order of their fronts, so that the assembly reads them as one stream.
  struct AssembledRow {
    int row, begin, count;
  };
  std::vector<Front> fronts_;
  std::vector<AssembledRow> rows_;     // rows_[layout.front_rows[s] ...] for front s
  std::vector<int> entry_, position_;  // each row's Jacobian entries and their positions in the front
  // Per e of layout.hessian_by_front: column-major offset in its front's
  // [K | S], K its first p columns, S the r × r rest.
  std::vector<int> hessian_to_;
  std::vector<double> row_values_;  // scratch: w J of one row, by e
  // The Schur complement being built and the one handed on: r × r each.
  std::vector<double> schur_[2];
  double operations_ = 0.0;
  double solve_operations_ = 0.0;
};

}  // namespace kleg
