#pragma once
/// Kinematic reachability, three rows per interval and leg in contact, in the
/// body (heading) frame: r_λ − b_λ ≤ R(ψ_i)ᵀ (S_λ(i) − c_i) ≤ r_λ + b_λ,
/// with ψ_i the reference heading, which is data, so the rows are linear.

#include <vector>

#include "kleg/core/blocks/interval_constraint.h"
#include "kleg/core/model/knot_reference.h"
#include "kleg/core/model/layout.h"
#include "kleg/core/scenario/robot.h"

namespace kleg {

/// What row r of a leg's reach box says: axis r % 3 of the leg of row r / 3
/// among `legs`, in the named frame.
RowMeaning reachRowMeaning(const std::vector<int>& legs, int r, const char* frame);

class ReachabilityConstraint : public IntervalConstraint {
 public:
  /// Intervals [first, end) with the legs of `legs` in contact; `robot_legs`
  /// gives every leg's nominal position and range.
  ReachabilityConstraint(const Layout& layout, const KnotReference& reference, const std::vector<Leg>& robot_legs,
                         int first, int end, const std::vector<int>& legs);

 protected:
  void valuesAt(int interval, const double* x, double* g) const override;
  void jacobianAt(int interval, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(int, const double*, const double*, SparseWriter&) const override {}  // linear
  /// The leg and the axis of its reach box, in the heading frame [m].
  RowMeaning describeRowAt(int interval, int r) const override;

 private:
  struct Contact {
    int foothold;
  };
  struct Instance {
    int com;
    Eigen::Matrix3d Rt;  // R(ψ_i)ᵀ
    std::vector<Contact> contacts;
  };
  /// The entries of R(ψ_i)ᵀ that are not exactly zero: ψ is data, so this
  /// pattern is fixed (three entries when ψ is a multiple of π/2, five else).
  struct Entry {
    int row, col;
    double value;
  };
  std::vector<std::vector<Entry>> entries_;  // per interval
  std::vector<Instance> instances_;
  std::vector<int> legs_;  // in contact, in row order
};

}  // namespace kleg
