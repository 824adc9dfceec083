#include "kleg/core/blocks/centroidal_dynamics_constraint.h"

#include <Eigen/Geometry>

namespace kleg {

using Eigen::Map;
using Eigen::Vector3d;

CentroidalDynamicsConstraint::CentroidalDynamicsConstraint(const Layout& layout, const KnotReference& reference,
                                                           double mass, const Eigen::Vector3d& gravity, int first,
                                                           int end, const std::vector<int>& legs)
    : IntervalConstraint("dynamics", first, end, layout.ang_mom >= 0 ? 9 : 6),
      mass_(mass),
      angular_(layout.ang_mom >= 0) {
  instances_.reserve(static_cast<std::size_t>(end - first));
  for (int i = first; i < end; ++i) {
    Instance inst;
    inst.c = layout.comIndex(i);
    inst.l = layout.linMomIndex(i);
    inst.k = angular_ ? layout.angMomIndex(i) : -1;
    inst.c_next = layout.comIndex(i + 1);
    inst.l_next = layout.linMomIndex(i + 1);
    inst.k_next = angular_ ? layout.angMomIndex(i + 1) : -1;
    inst.constant_force = mass * gravity + reference.external_force[static_cast<std::size_t>(i)];
    inst.contacts.reserve(legs.size());
    for (int leg : legs) inst.contacts.push_back(layout.contactIndex(i, leg));
    inst.step = layout.step(i);
    instances_.push_back(std::move(inst));
  }
}

void CentroidalDynamicsConstraint::rates(const Instance& n, const double* x, Vector3d& force,
                                         Vector3d& torque) const {
  const Map<const Vector3d> c(x + n.c);
  force = n.constant_force;
  torque = Vector3d::Zero();
  for (const Contact& contact : n.contacts) {
    const Map<const Vector3d> F(x + contact.force), S(x + contact.foothold);
    force += F;
    if (angular_) torque += (S - c).cross(F);
  }
}

void CentroidalDynamicsConstraint::valuesAt(int interval, const double* x, double* g) const {
  const Instance& n = at(interval);
  const double h = n.step.at(x);
  const Map<const Vector3d> c(x + n.c), l(x + n.l);
  Vector3d force_sum, torque;
  rates(n, x, force_sum, torque);
  Map<Vector3d> com_defect(g), lin_defect(g + 3);
  com_defect = Map<const Vector3d>(x + n.c_next) - c - (h / mass_) * l;
  lin_defect = Map<const Vector3d>(x + n.l_next) - l - h * force_sum;
  if (!angular_) return;
  Map<Vector3d> ang_defect(g + 6);
  ang_defect = Map<const Vector3d>(x + n.k_next) - Map<const Vector3d>(x + n.k) - h * torque;
}

void CentroidalDynamicsConstraint::jacobianAt(int interval, const double* x, int row, SparseWriter& J) const {
  const Instance& n = at(interval);
  const double h = n.step.at(x);
  const Map<const Vector3d> c(x + n.c);
  J.addDiagonal(row, n.c_next, 1.0);
  J.addDiagonal(row, n.c, -1.0);
  J.addDiagonal(row, n.l, -h / mass_);
  J.addDiagonal(row + 3, n.l_next, 1.0);
  J.addDiagonal(row + 3, n.l, -1.0);
  if (angular_) {
    J.addDiagonal(row + 6, n.k_next, 1.0);
    J.addDiagonal(row + 6, n.k, -1.0);
  }
  for (const Contact& contact : n.contacts) {
    const Map<const Vector3d> F(x + contact.force), S(x + contact.foothold);
    J.addDiagonal(row + 3, contact.force, -h);
    if (!angular_) continue;
    // ∂/∂F of −h (S − c) × F = −h [S − c]×;  ∂/∂S = h [F]×;  ∂/∂c = −h [F]×.
    J.addCrossBlock(row + 6, contact.force, S - c, -h);
    J.addCrossBlock(row + 6, contact.foothold, F, h);
    J.addCrossBlock(row + 6, n.c, F, -h);
  }
  if (!n.step.variable()) return;
  // ∂/∂d_p = −(1/n_p) (l/m, Σ F + m g + F_e, Σ (S − c) × F).
  const double w = n.step.per_duration;
  Vector3d force_sum, torque;
  rates(n, x, force_sum, torque);
  const Vector3d l = Map<const Vector3d>(x + n.l);
  for (int a = 0; a < 3; ++a) J.add(row + a, n.step.duration, -w / mass_ * l[a]);
  for (int a = 0; a < 3; ++a) J.add(row + 3 + a, n.step.duration, -w * force_sum[a]);
  if (angular_)
    for (int a = 0; a < 3; ++a) J.add(row + 6 + a, n.step.duration, -w * torque[a]);
}

void CentroidalDynamicsConstraint::hessianAt(int interval, const double* x, const double* multipliers,
                                             SparseWriter& H) const {
  // φ = −h μᵀ((S − c) × F) = h (S − c)ᵀ [μ]× F with μ the multipliers of (7):
  // ∂²φ/∂S∂F = h [μ]×,  ∂²φ/∂c∂F = −h [μ]×. Rows (5) and (6) are linear in
  // the states and forces.
  const Instance& n = at(interval);
  if (!angular_ && !n.step.variable()) return;
  const double h = n.step.at(x);
  const Map<const Vector3d> c(x + n.c);
  const Map<const Vector3d> mu_c(multipliers), mu_l(multipliers + 3);
  const Vector3d mu = angular_ ? Vector3d(Map<const Vector3d>(multipliers + 6)) : Vector3d::Zero();
  if (angular_)
    for (const Contact& contact : n.contacts) {
      H.addCrossBlock(contact.foothold, contact.force, mu, h);
      H.addCrossBlock(n.c, contact.force, mu, -h);
    }
  if (!n.step.variable()) return;
  // With h = w d_p: ∂²/∂d∂l = −(w/m) μ_c,  ∂²/∂d∂F = −w μ_l + w (S − c) × μ,
  // ∂²/∂d∂S = w μ × F,  ∂²/∂d∂c = −w Σ μ × F;  ∂²/∂d² = 0.
  const double w = n.step.per_duration;
  const int d = n.step.duration;
  for (int a = 0; a < 3; ++a) H.add(d, n.l + a, -w / mass_ * mu_c[a]);
  Vector3d d_com = Vector3d::Zero();
  for (const Contact& contact : n.contacts) {
    const Map<const Vector3d> F(x + contact.force), S(x + contact.foothold);
    const Vector3d d_force = -w * mu_l + w * (S - c).cross(mu);
    for (int a = 0; a < 3; ++a) H.add(d, contact.force + a, d_force[a]);
    if (!angular_) continue;
    const Vector3d d_foothold = w * mu.cross(F);
    for (int a = 0; a < 3; ++a) H.add(d, contact.foothold + a, d_foothold[a]);
    d_com -= d_foothold;
  }
  if (angular_ && !n.contacts.empty())
    for (int a = 0; a < 3; ++a) H.add(d, n.c + a, d_com[a]);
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
