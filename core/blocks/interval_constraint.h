#pragma once
/// The base of every time-sampled constraint: the same rows for each interval
/// i of a phase, filled by one function per instance.

#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

class IntervalConstraint : public ConstraintBlock {
 public:
  IntervalConstraint(std::string name, int first_interval, int end_interval, int rows_per_interval)
      : ConstraintBlock(std::move(name), (end_interval - first_interval) * rows_per_interval),
        first_(first_interval),
        end_(end_interval),
        rows_per_interval_(rows_per_interval) {}

  void values(const double* x, double* g) const final {
    for (int i = first_; i < end_; ++i) valuesAt(i, x, g + rowOf(i));
  }
  void jacobian(const double* x, SparseWriter& jacobian) const final {
    for (int i = first_; i < end_; ++i) jacobianAt(i, x, rowOf(i), jacobian);
  }
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const final {
    for (int i = first_; i < end_; ++i) hessianAt(i, x, multipliers + rowOf(i), hessian);
  }
  /// The interval of the row, and what describeRowAt says of it.
  RowMeaning describeRow(int row) const final {
    const int interval = first_ + row / rows_per_interval_;
    RowMeaning meaning = describeRowAt(interval, row % rows_per_interval_);
    meaning.interval = interval;
    return meaning;
  }

 protected:
  virtual void valuesAt(int interval, const double* x, double* g) const = 0;
  /// `row` is the first row of this interval within the block.
  virtual void jacobianAt(int interval, const double* x, int row, SparseWriter& jacobian) const = 0;
  virtual void hessianAt(int interval, const double* x, const double* multipliers, SparseWriter& hessian) const = 0;

  /// What the r-th row of an interval constrains; by default only its number.
  virtual RowMeaning describeRowAt(int /*interval*/, int r) const {
    RowMeaning meaning;
    meaning.what = "row " + std::to_string(r);
    return meaning;
  }

  int rowOf(int interval) const { return (interval - first_) * rows_per_interval_; }
  int first() const { return first_; }
  /// Rows are set per interval: r-th row of interval i.
  void setBounds(int interval, int r, double lower, double upper) {
    lower_[rowOf(interval) + r] = lower;
    upper_[rowOf(interval) + r] = upper;
  }

 private:
  int first_;
  int end_;
  int rows_per_interval_;
};

}  // namespace kleg
