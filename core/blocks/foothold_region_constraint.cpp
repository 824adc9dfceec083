#include "kleg/core/blocks/foothold_region_constraint.h"

#include <stdexcept>

namespace kleg {

FootholdRegionConstraint::FootholdRegionConstraint(std::vector<int> footholds, const std::vector<GroundBox>& boxes)
    : ConstraintBlock("foothold regions", 2 * static_cast<int>(footholds.size())), footholds_(std::move(footholds)) {
  if (boxes.size() != footholds_.size()) throw std::logic_error("one box per foothold is needed");
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    lower_.segment<2>(2 * static_cast<int>(r)) = boxes[r].lower;
    upper_.segment<2>(2 * static_cast<int>(r)) = boxes[r].upper;
  }
}

void FootholdRegionConstraint::values(const double* x, double* g) const {
  for (std::size_t r = 0; r < footholds_.size(); ++r) {
    g[2 * r] = x[footholds_[r]];
    g[2 * r + 1] = x[footholds_[r] + 1];
  }
}

void FootholdRegionConstraint::jacobian(const double*, SparseWriter& jacobian) const {
  for (std::size_t r = 0; r < footholds_.size(); ++r) {
    const int row = 2 * static_cast<int>(r);
    jacobian.add(row, footholds_[r], 1.0);
    jacobian.add(row + 1, footholds_[r] + 1, 1.0);
  }
}

RowMeaning FootholdRegionConstraint::describeRow(int row) const {
  return variableRow(footholds_[static_cast<std::size_t>(row / 2)] + row % 2,
                     row % 2 == 0 ? "S_x in its box of good ground" : "S_y in its box of good ground", "m");
}

}  // namespace kleg
