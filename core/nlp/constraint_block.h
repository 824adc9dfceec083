#pragma once
/// A block of constraint rows lower ≤ g(x) ≤ upper with exact derivatives.
/// Each block evaluates its rows, emits its Jacobian entries (rows relative to
/// the block) and the entries of Σ_r λ_r ∇²g_r. The emitted pattern must not
/// depend on x: it is recorded once when the problem is assembled. For
/// reports, a block also says what each of its rows constrains.

#include <Eigen/Core>
#include <string>

#include "kleg/core/nlp/sparse_writer.h"

namespace kleg {

/// What one row of a block constrains, so that a violated row can be named
/// ("friction LF, t = 1.24 s"). Fields a block cannot tell stay −1 or empty;
/// a row that concerns a single variable names it, and whoever knows the
/// layout of x finds its knot, interval or leg from that.
struct RowMeaning {
  int interval = -1;  ///< the interval i of the row
  int knot = -1;      ///< the knot i of the row
  int leg = -1;       ///< the leg λ of the row
  int variable = -1;  ///< the one variable the row concerns
  std::string what;   ///< the row itself, e.g. "μ f_n ≥ f_t1"
  std::string unit;   ///< the unit of g(x) in this row, e.g. "N"
};

/// The meaning of a row that concerns the one variable `variable`.
inline RowMeaning variableRow(int variable, std::string what = {}, std::string unit = {}) {
  RowMeaning meaning;
  meaning.variable = variable;
  meaning.what = std::move(what);
  meaning.unit = std::move(unit);
  return meaning;
}

class ConstraintBlock {
 public:
  ConstraintBlock(std::string name, int rows)
      : name_(std::move(name)),
        lower_(Eigen::VectorXd::Zero(rows)),
        upper_(Eigen::VectorXd::Zero(rows)) {}
  virtual ~ConstraintBlock() = default;

  const std::string& name() const { return name_; }
  int rows() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Bounds for the same rows; the Problem that holds the block keeps its
  /// copy in step (Problem::setConstraintBounds).
  void replaceBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
    lower_ = lower;
    upper_ = upper;
  }

  /// g(x) for this block's rows into g[0 .. rows).
  virtual void values(const double* x, double* g) const = 0;
  /// ∂g/∂x; rows relative to the block, columns global.
  virtual void jacobian(const double* x, SparseWriter& jacobian) const = 0;
  /// Σ_r multipliers[r] ∇²g_r (lower triangle, global indices). A block that is
  /// linear in x emits nothing and says so by implementing this empty; a
  /// block that emits nothing is taken to be linear, its Jacobian the same
  /// at every x (Problem::jacobianValues writes it once per solve).
  virtual void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const = 0;

  /// What row `row` (relative to the block) constrains; by default only its
  /// number.
  virtual RowMeaning describeRow(int row) const {
    RowMeaning meaning;
    meaning.what = "row " + std::to_string(row);
    return meaning;
  }

 protected:
  std::string name_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace kleg
