#pragma once
#include <vector>

#include <Eigen/Core>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/terrain/stone.h"

namespace kleg {

/// Keeps each foothold on its stepping stone, `margin` m inside its edge
/// (planner.stone_margin):
/// - a polygon stone, one linear row per side e (inward unit normal n_e,
///   n_e·p ≥ b_e on the stone):   n_e·S^{xy} ≥ b_e + margin;
/// - a circle stone (centre c, radius r), one quadratic row:
///   ‖S^{xy} − c‖² ≤ (r − margin)²,  ∇g = 2(S^{xy} − c),  ∇²g = 2I.
/// Both sets are convex and lie where the stone's top is flat once the margin
/// exceeds half the edge's smoothing band.
class StoneRegionConstraint : public ConstraintBlock {
 public:
  /// `footholds[r]` is the index of S^x of the r-th foothold, `stones[r]` its stone.
  StoneRegionConstraint(const std::vector<int>& footholds, const std::vector<Stone>& stones, double margin);
  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// The foothold, by its S^x, and the side or rim of its stone [m or m²].
  RowMeaning describeRow(int row) const override;

 private:
  struct Row {
    int foothold = 0;  ///< index of S^x
    bool circle = false;
    Eigen::Vector2d vector = Eigen::Vector2d::Zero();  ///< the side's normal n_e, or the centre c
  };
  std::vector<Row> rows_;
};

}  // namespace kleg
