#pragma once
/// A block of constraint rows lower ≤ g(x) ≤ upper with exact derivatives.
/// Each block evaluates its rows, emits its Jacobian entries (rows relative to
/// the block) and the entries of Σ_r λ_r ∇²g_r. The emitted pattern must not
/// depend on x: it is recorded once when the problem is assembled.

#include <Eigen/Core>
#include <string>

#include "kleg/core/nlp/sparse_writer.h"

namespace kleg {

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

  /// g(x) for this block's rows into g[0 .. rows).
  virtual void values(const double* x, double* g) const = 0;
  /// ∂g/∂x; rows relative to the block, columns global.
  virtual void jacobian(const double* x, SparseWriter& jacobian) const = 0;
  /// Σ_r multipliers[r] ∇²g_r (lower triangle, global indices). A block that is
  /// linear in x emits nothing and says so by implementing this empty.
  virtual void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const = 0;

 protected:
  std::string name_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace kleg
