#include "kleg/core/blocks/body_reachability_constraint.h"

#include "kleg/core/model/euler_rotation.h"

namespace kleg {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector3d;

BodyReachabilityConstraint::BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs,
                                                       int first, int end, const std::vector<int>& legs)
    : BodyReachabilityConstraint(layout, robot_legs, stanceFeet(layout, first, end, legs), Sampling::interval,
                                 "reachability") {}

BodyReachabilityConstraint::BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs,
                                                       std::vector<KnotFeet> samples)
    : BodyReachabilityConstraint(layout, robot_legs, std::move(samples), Sampling::knot, "swing reachability") {}

BodyReachabilityConstraint::BodyReachabilityConstraint(const Layout& layout, const std::vector<Leg>& robot_legs,
                                                       std::vector<KnotFeet> samples, Sampling sampling,
                                                       std::string name)
    : FootBoxConstraint(std::move(name), robot_legs, std::move(samples), sampling, "body") {
  for (const KnotFeet& s : this->samples())
    instances_.push_back({layout.comIndex(s.knot), layout.orientationIndex(s.knot)});
}

void BodyReachabilityConstraint::valuesAt(std::size_t sample, const double* x, double* g) const {
  const Instance& n = instances_[sample];
  const std::vector<int>& feet = samples()[sample].feet;
  const Map<const Vector3d> c(x + n.com);
  const Matrix3d Rt = EulerRotation::matrixOf(Map<const Vector3d>(x + n.theta)).transpose();
  for (std::size_t k = 0; k < feet.size(); ++k) {
    Map<Vector3d> local(g + 3 * k);
    local = Rt * (Map<const Vector3d>(x + feet[k]) - c);
  }
}

void BodyReachabilityConstraint::jacobianAt(std::size_t sample, const double* x, int row, SparseWriter& J) const {
  // ∂/∂S = Rᵀ, ∂/∂c = −Rᵀ, ∂/∂θ_j = ∂Rᵀ/∂θ_j (S − c).
  const Instance& n = instances_[sample];
  const std::vector<int>& feet = samples()[sample].feet;
  const Map<const Vector3d> c(x + n.com);
  const EulerRotation rotation(Map<const Vector3d>(x + n.theta));
  const Matrix3d Rt = rotation.matrix().transpose();
  for (std::size_t k = 0; k < feet.size(); ++k) {
    const int r0 = row + 3 * static_cast<int>(k);
    const Vector3d offset = Map<const Vector3d>(x + feet[k]) - c;
    Matrix3d d_theta;
    for (int j = 0; j < 3; ++j) d_theta.col(j) = rotation.partial(j).transpose() * offset;
    J.addBlock(r0, feet[k], Rt);
    J.addBlock(r0, n.com, -Rt);
    J.addBlock(r0, n.theta, d_theta);
  }
}

void BodyReachabilityConstraint::hessianAt(std::size_t sample, const double* x, const double* multipliers,
                                           SparseWriter& H) const {
  // φ = μᵀ Rᵀ (S − c) = (S − c)ᵀ R μ:  ∂²φ/∂θ_j∂θ_l = (S − c)ᵀ R_jl μ,
  // ∂²φ/∂θ_j∂S = R_j μ = −∂²φ/∂θ_j∂c; φ is linear in S and c together.
  const Instance& n = instances_[sample];
  const std::vector<int>& feet = samples()[sample].feet;
  if (feet.empty()) return;
  const Map<const Vector3d> c(x + n.com);
  const EulerRotation rotation(Map<const Vector3d>(x + n.theta));
  Matrix3d theta_theta = Matrix3d::Zero();
  Matrix3d theta_com = Matrix3d::Zero();  // column j: −Σ R_j μ
  for (std::size_t k = 0; k < feet.size(); ++k) {
    const Map<const Vector3d> mu(multipliers + 3 * k);
    const Vector3d offset = Map<const Vector3d>(x + feet[k]) - c;
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l <= j; ++l) theta_theta(j, l) += offset.dot(rotation.secondPartial(j, l) * mu);
      const Vector3d Rj_mu = rotation.partial(j) * mu;
      for (int a = 0; a < 3; ++a) H.add(feet[k] + a, n.theta + j, Rj_mu[a]);
      theta_com.col(j) -= Rj_mu;
    }
  }
  H.addSymmetricBlock(n.theta, theta_theta);  // reads the lower triangle
  for (int j = 0; j < 3; ++j)
    for (int a = 0; a < 3; ++a) H.add(n.com + a, n.theta + j, theta_com(a, j));
}

}  // namespace kleg
