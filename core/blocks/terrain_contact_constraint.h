#pragma once
#include <memory>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// Every foothold lies on the terrain: S^z − h(S^x, S^y) = 0, one row per foothold.
class TerrainContactConstraint : public ConstraintBlock {
 public:
  TerrainContactConstraint(std::vector<int> footholds, std::shared_ptr<const Terrain> terrain);
  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  /// −λ ∇²h on (S^x, S^y).
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// The foothold, by its S^x [m].
  RowMeaning describeRow(int row) const override;

 private:
  std::vector<int> footholds_;  // index of S^x of each foothold
  std::shared_ptr<const Terrain> terrain_;
};

}  // namespace kleg
