#pragma once
/// The rise of a jump: one row
///
///   c^z_apex − c^z_takeoff  ≥  apex
///
/// between two knots of the same flight. Linear in x, so its Hessian is empty.

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/problem/planning_problem.h"

namespace kleg::plugins {

class ApexHeightConstraint : public ConstraintBlock {
 public:
  /// `takeoff_knot` and `apex_knot` index the CoM knots; `apex` [m] is the rise.
  ApexHeightConstraint(std::string name, const Layout& layout, int takeoff_knot, int apex_knot, double apex);

  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// The rise, at the apex knot [m].
  RowMeaning describeRow(int row) const override;

 private:
  int takeoff_height_;  ///< index of c^z at the takeoff knot
  int apex_height_;     ///< index of c^z at the apex knot
};

}  // namespace kleg::plugins
