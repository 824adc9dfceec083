#include "kleg/core/blocks/orientation_dynamics_constraint.h"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "kleg/core/model/euler_rate_map.h"
#include "kleg/core/model/euler_rotation.h"

namespace kleg {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

/// The entries (row, column) of T that are not structurally zero: its third
/// column is e_z and its second has no z, whatever θ.
constexpr int kRateMapEntries[6][2] = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 2}};

}  // namespace

OrientationDynamicsConstraint::OrientationDynamicsConstraint(const Layout& layout, const Eigen::Matrix3d& body_inertia,
                                                             int first, int end)
    : IntervalConstraint("orientation dynamics", first, end, 3) {
  const Eigen::LLT<Matrix3d> llt(body_inertia);
  if (llt.info() != Eigen::Success || !body_inertia.isApprox(body_inertia.transpose()))
    throw std::invalid_argument("the body inertia is not symmetric positive definite");
  inverse_inertia_ = llt.solve(Matrix3d::Identity());
  inverse_inertia_ = 0.5 * (inverse_inertia_ + inverse_inertia_.transpose()).eval();
  for (int i = first; i < end; ++i)
    instances_.push_back(
        {layout.orientationIndex(i), layout.orientationIndex(i + 1), layout.angMomIndex(i), layout.step(i)});
}

void OrientationDynamicsConstraint::valuesAt(int interval, const double* x, double* g) const {
  const Instance& n = at(interval);
  const Map<const Vector3d> theta(x + n.theta), theta_next(x + n.theta_next), k(x + n.k);
  const Matrix3d R = EulerRotation::matrixOf(theta);
  const double h = n.step.at(x);
  Map<Vector3d> defect(g);
  defect = EulerRateMap(theta).matrix() * (theta_next - theta) - h * R * (inverse_inertia_ * (R.transpose() * k));
}

void OrientationDynamicsConstraint::jacobianAt(int interval, const double* x, int row, SparseWriter& J) const {
  const Instance& n = at(interval);
  const Map<const Vector3d> theta(x + n.theta), theta_next(x + n.theta_next), k(x + n.k);
  const EulerRotation rotation(theta);
  const EulerRateMap rates(theta);
  const Matrix3d& R = rotation.matrix();
  const Vector3d step = theta_next - theta;
  const Vector3d omega_body = inverse_inertia_ * (R.transpose() * k);  // I_b⁻¹ Rᵀ k
  const double h = n.step.at(x);

  // ∂/∂θ_i,j = ∂T/∂θ_j (θ_{i+1} − θ_i) − T e_j − h (∂R/∂θ_j I_b⁻¹ Rᵀ + R I_b⁻¹ ∂Rᵀ/∂θ_j) k.
  Matrix3d d_theta;
  for (int j = 0; j < 3; ++j) {
    const Matrix3d& Rj = rotation.partial(j);
    d_theta.col(j) = rates.partial(j) * step - rates.matrix().col(j) -
                     h * (Rj * omega_body + R * (inverse_inertia_ * (Rj.transpose() * k)));
  }
  J.addBlock(row, n.theta, d_theta);
  for (const auto& [r, c] : kRateMapEntries) J.add(row + r, n.theta_next + c, rates.matrix()(r, c));
  J.addBlock(row, n.k, -h * R * inverse_inertia_ * R.transpose());
  // ∂/∂d_p = −(1/n_p) R I_b⁻¹ Rᵀ k.
  if (n.step.variable()) {
    const Vector3d omega = R * omega_body;
    for (int a = 0; a < 3; ++a) J.add(row + a, n.step.duration, -n.step.per_duration * omega[a]);
  }
}

void OrientationDynamicsConstraint::hessianAt(int interval, const double* x, const double* multipliers,
                                              SparseWriter& H) const {
  // φ = μᵀ T(θ)(θ' − θ) − h μᵀ M(θ) k with M = R A Rᵀ, A = I_b⁻¹, θ' = θ_{i+1}:
  //   ∂²φ/∂θ_j∂θ_l = μᵀ T_jl (θ' − θ) − (T_jᵀμ)_l − (T_lᵀμ)_j − h μᵀ M_jl k
  //   ∂²φ/∂θ_j∂θ'  = T_jᵀ μ,   ∂²φ/∂θ_j∂k = −h M_j μ  (M_j symmetric)
  // with M_j = R_j A Rᵀ + R A R_jᵀ, M_jl = R_jl A Rᵀ + R_j A R_lᵀ + R_l A R_jᵀ + R A R_jlᵀ.
  // φ is linear in θ' and in k.
  const Instance& n = at(interval);
  const Map<const Vector3d> theta(x + n.theta), theta_next(x + n.theta_next), k(x + n.k);
  const Map<const Vector3d> mu(multipliers);
  const EulerRotation rotation(theta);
  const EulerRateMap rates(theta);
  const Matrix3d& R = rotation.matrix();
  const Matrix3d& A = inverse_inertia_;
  const Vector3d step = theta_next - theta;
  const Vector3d Rt_mu = R.transpose() * mu, Rt_k = R.transpose() * k;
  const double h = n.step.at(x);

  Matrix3d theta_theta;
  for (int j = 0; j < 3; ++j) {
    const Matrix3d& Rj = rotation.partial(j);
    const Vector3d Tj_mu = rates.partial(j).transpose() * mu;
    for (int l = 0; l <= j; ++l) {
      const Matrix3d& Rl = rotation.partial(l);
      const Matrix3d& Rjl = rotation.secondPartial(j, l);
      const double rotational = (Rjl.transpose() * mu).dot(A * Rt_k) +
                                (Rj.transpose() * mu).dot(A * (Rl.transpose() * k)) +
                                (Rl.transpose() * mu).dot(A * (Rj.transpose() * k)) +
                                Rt_mu.dot(A * (Rjl.transpose() * k));
      theta_theta(j, l) = mu.dot(rates.secondPartial(j, l) * step) - Tj_mu[l] -
                          rates.partial(l).col(j).dot(mu) - h * rotational;
      theta_theta(l, j) = theta_theta(j, l);
    }
  }
  H.addSymmetricBlock(n.theta, theta_theta);
  // ∂T/∂ϑ has only its first column, ∂T/∂ψ its first two; ∂T/∂φ = 0.
  const Vector3d Tpitch_mu = rates.partial(1).transpose() * mu, Tyaw_mu = rates.partial(2).transpose() * mu;
  H.add(n.theta_next, n.theta + 1, Tpitch_mu[0]);
  H.add(n.theta_next, n.theta + 2, Tyaw_mu[0]);
  H.add(n.theta_next + 1, n.theta + 2, Tyaw_mu[1]);
  for (int j = 0; j < 3; ++j) {
    const Matrix3d& Rj = rotation.partial(j);
    const Vector3d Mj_mu = Rj * (A * Rt_mu) + R * (A * (Rj.transpose() * mu));
    for (int a = 0; a < 3; ++a) H.add(n.k + a, n.theta + j, -h * Mj_mu[a]);
    // With h = w d_p: ∂²φ/∂d∂θ_j = −w kᵀ M_j μ.
    if (n.step.variable()) H.add(n.step.duration, n.theta + j, -n.step.per_duration * k.dot(Mj_mu));
  }
  // ∂²φ/∂d∂k = −w M μ; φ is linear in d_p.
  if (n.step.variable()) {
    const Vector3d M_mu = R * (A * Rt_mu);
    for (int a = 0; a < 3; ++a) H.add(n.step.duration, n.k + a, -n.step.per_duration * M_mu[a]);
  }
}

RowMeaning OrientationDynamicsConstraint::describeRowAt(int, int r) const {
  // Row r of T(θ)Δθ − Δt ω: an angular velocity times Δt, in radians.
  RowMeaning meaning;
  meaning.what = std::string("ω_") + "xyz"[r] + " Δt (orientation kinematics)";
  meaning.unit = "rad";
  return meaning;
}

}  // namespace kleg
