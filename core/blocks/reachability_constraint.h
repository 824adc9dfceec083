#pragma once
/// Kinematic reachability, three rows per foot, in the body (heading) frame:
/// r_λ − b_λ ≤ R(ψ_i)ᵀ (S_λ(i) − c_i) ≤ r_λ + b_λ, with ψ_i the reference
/// heading, which is data, so the rows are linear. A stance block checks the
/// legs in contact on each interval of a phase; a swing block the feet of the
/// optimized swings at their knots (airFeet).

#include <vector>

#include "kleg/core/blocks/foot_box_constraint.h"
#include "kleg/core/model/knot_reference.h"

namespace kleg {

class ReachabilityConstraint : public FootBoxConstraint {
 public:
  /// Intervals [first, end) with the legs of `legs` in contact; `robot_legs`
  /// gives every leg's nominal position and range.
  ReachabilityConstraint(const Layout& layout, const KnotReference& reference, const std::vector<Leg>& robot_legs,
                         int first, int end, const std::vector<int>& legs);
  /// The feet of `samples`, each at its knot: the swing feet's box.
  ReachabilityConstraint(const Layout& layout, const KnotReference& reference, const std::vector<Leg>& robot_legs,
                         std::vector<KnotFeet> samples);

 protected:
  void valuesAt(std::size_t sample, const double* x, double* g) const override;
  void jacobianAt(std::size_t sample, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(std::size_t, const double*, const double*, SparseWriter&) const override {}  // linear

 private:
  ReachabilityConstraint(const Layout& layout, const KnotReference& reference, const std::vector<Leg>& robot_legs,
                         std::vector<KnotFeet> samples, Sampling sampling, std::string name);

  /// The entries of R(ψ_i)ᵀ that are not exactly zero: ψ is data, so this
  /// pattern is fixed (three entries when ψ is a multiple of π/2, five else).
  struct Entry {
    int row, col;
    double value;
  };
  struct Instance {
    int com;
    Eigen::Matrix3d Rt;  // R(ψ_i)ᵀ
    std::vector<Entry> entries;
  };
  std::vector<Instance> instances_;  // per sample
};

}  // namespace kleg
