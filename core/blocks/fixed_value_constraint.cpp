#include "kleg/core/blocks/fixed_value_constraint.h"

namespace kleg {

FixedValueConstraint::FixedValueConstraint(std::string name, std::vector<int> indices,
                                           const std::vector<double>& values)
    : ConstraintBlock(std::move(name), static_cast<int>(indices.size())), indices_(std::move(indices)) {
  for (std::size_t r = 0; r < values.size(); ++r) lower_[static_cast<int>(r)] = upper_[static_cast<int>(r)] = values[r];
}

void FixedValueConstraint::values(const double* x, double* g) const {
  for (std::size_t r = 0; r < indices_.size(); ++r) g[r] = x[indices_[r]];
}

void FixedValueConstraint::jacobian(const double*, SparseWriter& jacobian) const {
  for (std::size_t r = 0; r < indices_.size(); ++r) jacobian.add(static_cast<int>(r), indices_[r], 1.0);
}

RowMeaning FixedValueConstraint::describeRow(int row) const {
  return variableRow(indices_[static_cast<std::size_t>(row)]);
}

}  // namespace kleg
