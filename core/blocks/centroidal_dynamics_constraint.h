#pragma once
/// The discrete centroidal dynamics of docs/model.md (explicit Euler), nine
/// rows per interval i (six for the point-mass model, whose layout has no k:
/// then (7) is left out):
///
///   c_{i+1} − c_i − (Δt/m) l_i                                = 0   (5)
///   l_{i+1} − l_i − Δt (Σ_{λ∈C(i)} F_λ,i + m g + F_e,i)       = 0   (6)
///   k_{i+1} − k_i − Δt Σ_{λ∈C(i)} (S_λ(i) − c_i) × F_λ,i      = 0   (7)
///
/// (7) uses the moment of a contact force about the CoM, (S − c) × F: a foot
/// ahead of the CoM (+x) pushing up (+z) gives a torque along −y.
///
/// Where the phase durations are variables, Δt is the interval's h = d_p/n_p
/// (IntervalStep) and every row is also a function of d_p: its derivative
/// in d_p is −1/n_p times the rate the row integrates.

#include <vector>

#include "kleg/core/blocks/interval_constraint.h"
#include "kleg/core/model/knot_reference.h"
#include "kleg/core/model/layout.h"

namespace kleg {

class CentroidalDynamicsConstraint : public IntervalConstraint {
 public:
  /// Intervals [first, end) with the legs of `legs` in contact.
  CentroidalDynamicsConstraint(const Layout& layout, const KnotReference& reference, double mass,
                               const Eigen::Vector3d& gravity, int first, int end, const std::vector<int>& legs);

 protected:
  void valuesAt(int interval, const double* x, double* g) const override;
  void jacobianAt(int interval, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(int interval, const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// Rows 0–2 are (5) for c [m], 3–5 (6) for l [kg·m/s], 6–8 (7) for k [kg·m²/s].
  RowMeaning describeRowAt(int interval, int r) const override;

 private:
  using Contact = ContactIndex;
  struct Instance {
    int c, l, k;           ///< knot i
    int c_next, l_next, k_next;  ///< knot i + 1
    Eigen::Vector3d constant_force;  ///< m g + F_e,i
    std::vector<Contact> contacts;
    IntervalStep step;  ///< Δt, or h_p = d_p / n_p
  };
  /// Σ F_λ + m g + F_e and Σ (S_λ − c) × F_λ (zero without rows (7)) at x.
  void rates(const Instance& n, const double* x, Eigen::Vector3d& force, Eigen::Vector3d& torque) const;
  const Instance& at(int interval) const { return instances_[static_cast<std::size_t>(interval - first())]; }

  double mass_;
  bool angular_;  ///< rows (7) are there: the layout has k
  std::vector<Instance> instances_;
};

}  // namespace kleg
