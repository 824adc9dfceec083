#pragma once
#include <vector>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/terrain/ground_box.h"

namespace kleg {

/// Keeps footholds on safe ground: each foothold S in the box of foothold
/// cells the terrain pass grew around its snapped position,
///   lower^x ≤ S^x ≤ upper^x,   lower^y ≤ S^y ≤ upper^y,
/// two linear rows per foothold. The box is convex and holds no gap, no-go
/// region or steep cell, so the NLP may slide a foot within it but never onto
/// bad ground.
class FootholdRegionConstraint : public ConstraintBlock {
 public:
  /// `footholds[r]` is the index of S^x of the r-th foothold, `boxes[r]` its box.
  FootholdRegionConstraint(std::vector<int> footholds, const std::vector<GroundBox>& boxes);
  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double*, const double*, SparseWriter&) const override {}  // linear
  /// The foothold, by its S^x or S^y, and the side of its box [m].
  RowMeaning describeRow(int row) const override;

 private:
  std::vector<int> footholds_;
};

}  // namespace kleg
