#include "kleg/core/blocks/terrain_contact_constraint.h"

namespace kleg {

TerrainContactConstraint::TerrainContactConstraint(std::vector<int> footholds, std::shared_ptr<const Terrain> terrain)
    : ConstraintBlock("terrain contact", static_cast<int>(footholds.size())),
      footholds_(std::move(footholds)),
      terrain_(std::move(terrain)) {}

void TerrainContactConstraint::values(const double* x, double* g) const {
  for (std::size_t r = 0; r < footholds_.size(); ++r) {
    const double* S = x + footholds_[r];
    g[r] = S[2] - terrain_->height(S[0], S[1]);
  }
}

void TerrainContactConstraint::jacobian(const double* x, SparseWriter& jacobian) const {
  for (std::size_t r = 0; r < footholds_.size(); ++r) {
    const int s = footholds_[r];
    const Eigen::Vector2d grad = terrain_->gradient(x[s], x[s + 1]);
    const int row = static_cast<int>(r);
    jacobian.add(row, s, -grad.x());
    jacobian.add(row, s + 1, -grad.y());
    jacobian.add(row, s + 2, 1.0);
  }
}

void TerrainContactConstraint::hessian(const double* x, const double* multipliers, SparseWriter& hessian) const {
  for (std::size_t r = 0; r < footholds_.size(); ++r) {
    const int s = footholds_[r];
    hessian.addSymmetricBlock(s, -multipliers[r] * terrain_->hessian(x[s], x[s + 1]));
  }
}

RowMeaning TerrainContactConstraint::describeRow(int row) const {
  return variableRow(footholds_[static_cast<std::size_t>(row)], "S_z = h(S_x, S_y)", "m");
}

}  // namespace kleg
