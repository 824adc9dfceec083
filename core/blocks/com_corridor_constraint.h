#pragma once
#include <vector>

#include <Eigen/Core>

#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

/// Keeps the CoM out of the no-go regions: at every knot i the CoM stays in
/// the disc around the reference,
///   ‖c_i^{xy} − p_i‖² ≤ ρ_i²,   ρ_i = ½ d(p_i),
/// where p_i = c_ref^{xy}(t_i) and d(p_i) is the distance from p_i to the
/// nearest no-go region. By the triangle inequality the CoM then keeps at
/// least ½ d(p_i) from every region, whatever their shape (circles and
/// polygons, convex or not), and each row's feasible set is convex.
/// One row per knot; ∇g = 2(c − p) on (c^x, c^y), ∇²g = 2I.
class ComCorridorConstraint : public ConstraintBlock {
 public:
  /// `com[i]` is the index of c_i^x, `centers[i]` = p_i, `radii[i]` = ρ_i > 0 [m].
  ComCorridorConstraint(std::vector<int> com, std::vector<Eigen::Vector2d> centers, const std::vector<double>& radii);
  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// The row of knot i, by its c_i^x [m²].
  RowMeaning describeRow(int row) const override;

 private:
  std::vector<int> com_;
  std::vector<Eigen::Vector2d> centers_;
};

}  // namespace kleg
