#pragma once
#include <vector>

#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

/// Equalities x_j = v_j: the boundary conditions c_0 = c_start, l_0 = k_0 = 0,
/// c_N^{x,y} = goal and l_N = k_N = 0 (written as rows, not bounds, so every
/// solver sees them the same way).
class FixedValueConstraint : public ConstraintBlock {
 public:
  FixedValueConstraint(std::string name, std::vector<int> indices, const std::vector<double>& values);
  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double*, const double*, SparseWriter&) const override {}  // linear
  /// The variable the row fixes; its name and unit are the variable's.
  RowMeaning describeRow(int row) const override;

 private:
  std::vector<int> indices_;
};

}  // namespace kleg
