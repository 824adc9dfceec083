#include "kleg/core/diagnosis/upper_bound_rows.h"

#include <limits>

namespace kleg {

UpperBoundRows::UpperBoundRows(std::string name, std::vector<int> variables, const std::vector<double>& upper,
                               std::string what, std::string unit)
    : ConstraintBlock(std::move(name), static_cast<int>(variables.size())), variables_(std::move(variables)),
      what_(std::move(what)), unit_(std::move(unit)) {
  lower_.setConstant(-std::numeric_limits<double>::infinity());
  for (int r = 0; r < rows(); ++r) upper_[r] = upper[static_cast<std::size_t>(r)];
}

void UpperBoundRows::values(const double* x, double* g) const {
  for (int r = 0; r < rows(); ++r) g[r] = x[variables_[static_cast<std::size_t>(r)]];
}

void UpperBoundRows::jacobian(const double*, SparseWriter& jacobian) const {
  for (int r = 0; r < rows(); ++r) jacobian.add(r, variables_[static_cast<std::size_t>(r)], 1.0);
}

RowMeaning UpperBoundRows::describeRow(int row) const {
  return variableRow(variables_[static_cast<std::size_t>(row)], what_, unit_);
}

}  // namespace kleg
