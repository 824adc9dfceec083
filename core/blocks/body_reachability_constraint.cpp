#include "kleg/core/blocks/body_reachability_constraint.h"

#include "kleg/core/blocks/reachability_constraint.h"
#include "kleg/core/model/euler_rotation.h"

namespace kleg {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector3d;

BodyReachabilityConstraint::BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs,
                                                       int first, int end, const std::vector<int>& legs)
    : IntervalConstraint("reachability", first, end, 3 * static_cast<int>(legs.size())), legs_(legs) {
  for (int i = first; i < end; ++i) {
    Instance inst{layout.comIndex(i), layout.orientationIndex(i), {}};
    for (std::size_t c = 0; c < legs.size(); ++c) {
      const Leg& leg = robot_legs[static_cast<std::size_t>(legs[c])];
      inst.footholds.push_back(layout.footholdIndex(i, legs[c]));
      for (int a = 0; a < 3; ++a)
        setBounds(i, 3 * static_cast<int>(c) + a, leg.nominal[a] - leg.range[a], leg.nominal[a] + leg.range[a]);
    }
    instances_.push_back(std::move(inst));
  }
}

void BodyReachabilityConstraint::valuesAt(int interval, const double* x, double* g) const {
  const Instance& n = at(interval);
  const Map<const Vector3d> c(x + n.com);
  const Matrix3d Rt = EulerRotation(Map<const Vector3d>(x + n.theta)).matrix().transpose();
  for (std::size_t k = 0; k < n.footholds.size(); ++k) {
    Map<Vector3d> local(g + 3 * k);
    local = Rt * (Map<const Vector3d>(x + n.footholds[k]) - c);
  }
}

void BodyReachabilityConstraint::jacobianAt(int interval, const double* x, int row, SparseWriter& J) const {
  // ∂/∂S = Rᵀ, ∂/∂c = −Rᵀ, ∂/∂θ_j = ∂Rᵀ/∂θ_j (S − c).
  const Instance& n = at(interval);
  const Map<const Vector3d> c(x + n.com);
  const EulerRotation rotation(Map<const Vector3d>(x + n.theta));
  const Matrix3d Rt = rotation.matrix().transpose();
  for (std::size_t k = 0; k < n.footholds.size(); ++k) {
    const int r0 = row + 3 * static_cast<int>(k);
    const Vector3d offset = Map<const Vector3d>(x + n.footholds[k]) - c;
    Matrix3d d_theta;
    for (int j = 0; j < 3; ++j) d_theta.col(j) = rotation.partial(j).transpose() * offset;
    J.addBlock(r0, n.footholds[k], Rt);
    J.addBlock(r0, n.com, -Rt);
    J.addBlock(r0, n.theta, d_theta);
  }
}

void BodyReachabilityConstraint::hessianAt(int interval, const double* x, const double* multipliers,
                                           SparseWriter& H) const {
  // φ = μᵀ Rᵀ (S − c) = (S − c)ᵀ R μ:  ∂²φ/∂θ_j∂θ_l = (S − c)ᵀ R_jl μ,
  // ∂²φ/∂θ_j∂S = R_j μ = −∂²φ/∂θ_j∂c; φ is linear in S and c together.
  const Instance& n = at(interval);
  if (n.footholds.empty()) return;
  const Map<const Vector3d> c(x + n.com);
  const EulerRotation rotation(Map<const Vector3d>(x + n.theta));
  Matrix3d theta_theta = Matrix3d::Zero();
  Matrix3d theta_com = Matrix3d::Zero();  // column j: −Σ R_j μ
  for (std::size_t k = 0; k < n.footholds.size(); ++k) {
    const Map<const Vector3d> mu(multipliers + 3 * k);
    const Vector3d offset = Map<const Vector3d>(x + n.footholds[k]) - c;
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l <= j; ++l) theta_theta(j, l) += offset.dot(rotation.secondPartial(j, l) * mu);
      const Vector3d Rj_mu = rotation.partial(j) * mu;
      for (int a = 0; a < 3; ++a) H.add(n.footholds[k] + a, n.theta + j, Rj_mu[a]);
      theta_com.col(j) -= Rj_mu;
    }
  }
  H.addSymmetricBlock(n.theta, theta_theta);  // reads the lower triangle
  for (int j = 0; j < 3; ++j)
    for (int a = 0; a < 3; ++a) H.add(n.com + a, n.theta + j, theta_com(a, j));
}

RowMeaning BodyReachabilityConstraint::describeRowAt(int, int r) const { return reachRowMeaning(legs_, r, "body"); }

}  // namespace kleg
