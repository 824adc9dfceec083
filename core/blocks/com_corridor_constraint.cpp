#include "kleg/core/blocks/com_corridor_constraint.h"

#include <stdexcept>

#include "kleg/core/scenario/robot.h"

namespace kleg {

ComCorridorConstraint::ComCorridorConstraint(std::vector<int> com, std::vector<Eigen::Vector2d> centers,
                                             const std::vector<double>& radii)
    : ConstraintBlock("com corridor", static_cast<int>(com.size())),
      com_(std::move(com)),
      centers_(std::move(centers)) {
  if (centers_.size() != com_.size() || radii.size() != com_.size())
    throw std::logic_error("one corridor centre and radius per knot is needed");
  for (std::size_t i = 0; i < radii.size(); ++i) {
    if (!(radii[i] > 0.0)) throw std::logic_error("a corridor radius must be positive");
    lower_[static_cast<int>(i)] = -kInfinity;
    upper_[static_cast<int>(i)] = radii[i] * radii[i];
  }
}

void ComCorridorConstraint::values(const double* x, double* g) const {
  for (std::size_t i = 0; i < com_.size(); ++i)
    g[i] = (Eigen::Map<const Eigen::Vector2d>(x + com_[i]) - centers_[i]).squaredNorm();
}

void ComCorridorConstraint::jacobian(const double* x, SparseWriter& jacobian) const {
  for (std::size_t i = 0; i < com_.size(); ++i) {
    const Eigen::Vector2d d = Eigen::Map<const Eigen::Vector2d>(x + com_[i]) - centers_[i];
    jacobian.add(static_cast<int>(i), com_[i], 2.0 * d.x());
    jacobian.add(static_cast<int>(i), com_[i] + 1, 2.0 * d.y());
  }
}

void ComCorridorConstraint::hessian(const double*, const double* multipliers, SparseWriter& hessian) const {
  for (std::size_t i = 0; i < com_.size(); ++i) hessian.addDiagonal(com_[i], com_[i], 2.0 * multipliers[i], 2);
}

RowMeaning ComCorridorConstraint::describeRow(int row) const {
  return variableRow(com_[static_cast<std::size_t>(row)], "‖c_xy − p‖² ≤ ρ²", "m²");
}

}  // namespace kleg
