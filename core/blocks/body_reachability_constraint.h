#pragma once
/// Kinematic reachability in the frame of the rotating body (rigid-body
/// model), three rows per foot (the legs in contact on each interval of a
/// phase, or the swing feet at their knots):
///
///   r_λ − b_λ ≤ R(θ_i)ᵀ (S_λ(i) − c_i) ≤ r_λ + b_λ
///
/// with θ_i = (roll, pitch, yaw) a variable and R(θ) = R_z R_y R_x. At zero
/// roll and pitch these are the rows of ReachabilityConstraint at yaw ψ_i.

#include <vector>

#include "kleg/core/blocks/foot_box_constraint.h"

namespace kleg {

class BodyReachabilityConstraint : public FootBoxConstraint {
 public:
  /// Intervals [first, end) with the legs of `legs` in contact; `robot_legs`
  /// gives every leg's nominal position and range.
  BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs, int first, int end,
                             const std::vector<int>& legs);
  /// The feet of `samples`, each at its knot: the swing feet's box.
  BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs, std::vector<KnotFeet> samples);

 protected:
  void valuesAt(std::size_t sample, const double* x, double* g) const override;
  void jacobianAt(std::size_t sample, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(std::size_t sample, const double* x, const double* multipliers,
                 SparseWriter& hessian) const override;

 private:
  BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs, std::vector<KnotFeet> samples,
                             Sampling sampling, std::string name);

  struct Instance {
    int com;
    int theta;
  };
  std::vector<Instance> instances_;  ///< per sample
};

}  // namespace kleg
