#pragma once
/// Kinematic reachability in the frame of the rotating body (rigid-body
/// model), three rows per interval and leg in contact:
///
///   r_λ − b_λ ≤ R(θ_i)ᵀ (S_λ(i) − c_i) ≤ r_λ + b_λ
///
/// with θ_i = (roll, pitch, yaw) a variable and R(θ) = R_z R_y R_x. At zero
/// roll and pitch these are the rows of ReachabilityConstraint at yaw ψ_i.

#include <vector>

#include "kleg/core/blocks/interval_constraint.h"
#include "kleg/core/model/layout.h"
#include "kleg/core/scenario/robot.h"

namespace kleg {

class BodyReachabilityConstraint : public IntervalConstraint {
 public:
  /// Intervals [first, end) with the legs of `legs` in contact; `robot_legs`
  /// gives every leg's nominal position and range.
  BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs, int first, int end,
                             const std::vector<int>& legs);

 protected:
  void valuesAt(int interval, const double* x, double* g) const override;
  void jacobianAt(int interval, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(int interval, const double* x, const double* multipliers, SparseWriter& hessian) const override;
  RowMeaning describeRowAt(int interval, int r) const override;

 private:
  struct Instance {
    int com;
    int theta;
    std::vector<int> footholds;  ///< S_λ(i), one per leg in contact
  };
  const Instance& at(int interval) const { return instances_[static_cast<std::size_t>(interval - first())]; }

  std::vector<Instance> instances_;
  std::vector<int> legs_;  ///< in contact, in row order
};

}  // namespace kleg
