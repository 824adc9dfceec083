#include "kleg/core/blocks/duration_sum_constraint.h"

namespace kleg {

DurationSumConstraint::DurationSumConstraint(int first, int count, double horizon)
    : ConstraintBlock("horizon", 1), first_(first), count_(count) {
  lower_[0] = horizon;
  upper_[0] = horizon;
}

void DurationSumConstraint::values(const double* x, double* g) const {
  double total = 0.0;
  for (int p = 0; p < count_; ++p) total += x[first_ + p];
  g[0] = total;
}

void DurationSumConstraint::jacobian(const double*, SparseWriter& jacobian) const {
  for (int p = 0; p < count_; ++p) jacobian.add(0, first_ + p, 1.0);
}

RowMeaning DurationSumConstraint::describeRow(int) const {
  RowMeaning meaning;
  meaning.interval = 0;  // it spans the horizon, from its first interval
  meaning.what = "Σ d_p = T (phase durations fill the horizon)";
  meaning.unit = "s";
  return meaning;
}

}  // namespace kleg
