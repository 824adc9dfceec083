#include "kleg/core/blocks/centroidal_dynamics_constraint.h"

#include <Eigen/Geometry>

namespace kleg {

using Eigen::Map;
using Eigen::Vector3d;

CentroidalDynamicsConstraint::CentroidalDynamicsConstraint(const Layout& layout, const KnotReference& reference,
                                                           double mass, const Eigen::Vector3d& gravity, int first,
                                                           int end, const std::vector<int>& legs)
    : IntervalConstraint("dynamics", first, end, layout.ang_mom >= 0 ? 9 : 6),
      dt_(layout.dt),
      mass_(mass),
      angular_(layout.ang_mom >= 0) {
  for (int i = first; i < end; ++i) {
    Instance inst;
    inst.c = layout.comIndex(i);
    inst.l = layout.linMomIndex(i);
    inst.k = angular_ ? layout.angMomIndex(i) : -1;
    inst.c_next = layout.comIndex(i + 1);
    inst.l_next = layout.linMomIndex(i + 1);
    inst.k_next = angular_ ? layout.angMomIndex(i + 1) : -1;
    inst.constant_force = mass * gravity + reference.external_force[static_cast<std::size_t>(i)];
    for (int leg : legs) inst.contacts.push_back(layout.contactIndex(i, leg));
    instances_.push_back(std::move(inst));
  }
}

void CentroidalDynamicsConstraint::valuesAt(int interval, const double* x, double* g) const {
  const Instance& n = at(interval);
  const Map<const Vector3d> c(x + n.c), l(x + n.l);
  Vector3d force_sum = n.constant_force;
  Vector3d torque = Vector3d::Zero();
  for (const Contact& contact : n.contacts) {
    const Map<const Vector3d> F(x + contact.force), S(x + contact.foothold);
    force_sum += F;
    if (angular_) torque += (S - c).cross(F);
  }
  Map<Vector3d> com_defect(g), lin_defect(g + 3);
  com_defect = Map<const Vector3d>(x + n.c_next) - c - (dt_ / mass_) * l;
  lin_defect = Map<const Vector3d>(x + n.l_next) - l - dt_ * force_sum;
  if (!angular_) return;
  Map<Vector3d> ang_defect(g + 6);
  ang_defect = Map<const Vector3d>(x + n.k_next) - Map<const Vector3d>(x + n.k) - dt_ * torque;
}

void CentroidalDynamicsConstraint::jacobianAt(int interval, const double* x, int row, SparseWriter& J) const {
  const Instance& n = at(interval);
  const Map<const Vector3d> c(x + n.c);
  J.addDiagonal(row, n.c_next, 1.0);
  J.addDiagonal(row, n.c, -1.0);
  J.addDiagonal(row, n.l, -dt_ / mass_);
  J.addDiagonal(row + 3, n.l_next, 1.0);
  J.addDiagonal(row + 3, n.l, -1.0);
  if (angular_) {
    J.addDiagonal(row + 6, n.k_next, 1.0);
    J.addDiagonal(row + 6, n.k, -1.0);
  }
  for (const Contact& contact : n.contacts) {
    const Map<const Vector3d> F(x + contact.force), S(x + contact.foothold);
    J.addDiagonal(row + 3, contact.force, -dt_);
    if (!angular_) continue;
    // ∂/∂F of −Δt (S − c) × F = −Δt [S − c]×;  ∂/∂S = Δt [F]×;  ∂/∂c = −Δt [F]×.
    J.addCrossBlock(row + 6, contact.force, S - c, -dt_);
    J.addCrossBlock(row + 6, contact.foothold, F, dt_);
    J.addCrossBlock(row + 6, n.c, F, -dt_);
  }
}

void CentroidalDynamicsConstraint::hessianAt(int interval, const double*, const double* multipliers,
                                             SparseWriter& H) const {
  // φ = −Δt μᵀ((S − c) × F) = Δt (S − c)ᵀ [μ]× F with μ the multipliers of (7):
  // ∂²φ/∂S∂F = Δt [μ]×,  ∂²φ/∂c∂F = −Δt [μ]×. Rows (5) and (6) are linear.
  if (!angular_) return;
  const Instance& n = at(interval);
  const Map<const Vector3d> mu(multipliers + 6);
  for (const Contact& contact : n.contacts) {
    H.addCrossBlock(contact.foothold, contact.force, mu, dt_);
    H.addCrossBlock(n.c, contact.force, mu, -dt_);
  }
}

RowMeaning CentroidalDynamicsConstraint::describeRowAt(int, int r) const {
  static const char* const kState[] = {"c", "l", "k"};
  static const char* const kUnit[] = {"m", "kg·m/s", "kg·m²/s"};
  RowMeaning meaning;
  meaning.what = std::string(kState[r / 3]) + "_" + "xyz"[r % 3];
  meaning.unit = kUnit[r / 3];
  return meaning;
}

}  // namespace kleg
