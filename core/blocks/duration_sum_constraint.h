#pragma once
/// The horizon of a gait whose phase durations are variables: one row
///
///   Σ_p d_p = T
///
/// so that the phases, however they stretch or shrink, still fill the
/// written horizon T.

#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

class DurationSumConstraint : public ConstraintBlock {
 public:
  /// d_p at x[first + p] for p = 0 .. count − 1; T in seconds.
  DurationSumConstraint(int first, int count, double horizon);
  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double*, const double*, SparseWriter&) const override {}  // linear
  RowMeaning describeRow(int row) const override;

 private:
  int first_;
  int count_;
};

}  // namespace kleg
