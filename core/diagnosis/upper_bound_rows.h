#pragma once
/// Variable bounds x_j ≤ u_j as rows, so that they can take slack in the
/// elastic problem (F^z ≤ f_max on flat ground).

#include <string>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

class UpperBoundRows : public ConstraintBlock {
 public:
  /// Row r: x[variables[r]] ≤ upper[r], described as `what` in `unit`.
  UpperBoundRows(std::string name, std::vector<int> variables, const std::vector<double>& upper, std::string what,
                 std::string unit);

  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double*, const double*, SparseWriter&) const override {}  // linear
  RowMeaning describeRow(int row) const override;

 private:
  std::vector<int> variables_;
  std::string what_, unit_;
};

}  // namespace kleg
