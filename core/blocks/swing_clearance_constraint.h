#pragma once
/// Optimized swings keep the foot above the ground, one row per variable
/// P_λ,j of an air run a..b:
///
///   P^z − h̄(P^x, P^y) ≥ swing_clearance   where min(j − a, b + 1 − j) ≥ max(1, ⌈0.1 n⌉),
///   P^z − h̄(P^x, P^y) ≥ 0                 at the other variable knots,
///
/// n = b + 1 − a, h̄ the height field of the run (AirRun::inClearanceWindow).

#include <memory>
#include <vector>

#include "kleg/core/blocks/height_field.h"
#include "kleg/core/model/layout.h"
#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

class SwingClearanceConstraint : public ConstraintBlock {
 public:
  /// `fields` holds h̄ of each of layout.air_runs, in their order.
  SwingClearanceConstraint(const Layout& layout, double clearance,
                           std::vector<std::shared_ptr<const HeightField>> fields);

  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// The leg, the knot and which bound the row holds [m].
  RowMeaning describeRow(int row) const override;

 private:
  struct Row {
    int foot;  ///< P^x of P_λ,j
    int knot;
    int leg;
    bool window;  ///< held to the clearance, not only above the ground
    const HeightField* field;
  };
  std::vector<std::shared_ptr<const HeightField>> fields_;
  std::vector<Row> rows_;
};

}  // namespace kleg
