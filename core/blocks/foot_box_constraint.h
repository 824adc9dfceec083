#pragma once
/// The base of the reach-box blocks: three rows per foot, the feet grouped by
/// the knot whose CoM (and orientation) they are measured from,
///
///   r_λ − b_λ ≤ (the foot in the body frame at knot i) ≤ r_λ + b_λ.
///
/// A stance block checks S_λ(i) on each interval i of a phase; the swing
/// block checks the air feet of optimized swings at their knots. Rows of one
/// knot follow each other, in the order of its feet.

#include <vector>

#include "kleg/core/model/layout.h"
#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/scenario/robot.h"

namespace kleg {

/// Feet measured from knot i: the position variable of each of some legs.
struct KnotFeet {
  int knot = 0;
  std::vector<int> legs;
  std::vector<int> feet;  ///< index of each leg's position in x
};

/// The stance feet of intervals [first, end): knot i with S_λ(i) of each leg of `legs`.
std::vector<KnotFeet> stanceFeet(const Layout& layout, int first, int end, const std::vector<int>& legs);
/// The feet of the air runs of optimized swings, at every knot a..b+1 of each
/// run where the foot has a position, except touch-down knots b+1, which the
/// stance block of the next contact run checks already.
std::vector<KnotFeet> airFeet(const Layout& layout);

class FootBoxConstraint : public ConstraintBlock {
 public:
  /// Where the rows are said to be in reports: on the interval i (stance) or at the knot i (swing).
  enum class Sampling { interval, knot };

  FootBoxConstraint(std::string name, const std::vector<Leg>& robot_legs, std::vector<KnotFeet> samples,
                    Sampling sampling, const char* frame);

  void values(const double* x, double* g) const final;
  void jacobian(const double* x, SparseWriter& jacobian) const final;
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const final;
  /// The leg, the axis of its box and the frame, on its interval or at its knot [m].
  RowMeaning describeRow(int row) const final;

 protected:
  /// The rows of one sample: 3 per foot from g, row or multipliers on.
  virtual void valuesAt(std::size_t sample, const double* x, double* g) const = 0;
  virtual void jacobianAt(std::size_t sample, const double* x, int row, SparseWriter& jacobian) const = 0;
  virtual void hessianAt(std::size_t sample, const double* x, const double* multipliers,
                         SparseWriter& hessian) const = 0;

  const std::vector<KnotFeet>& samples() const { return samples_; }

 private:
  std::vector<KnotFeet> samples_;
  std::vector<int> first_row_;  ///< per sample
  Sampling sampling_;
  const char* frame_;
};

}  // namespace kleg
