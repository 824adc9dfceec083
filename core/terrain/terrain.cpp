#include "kleg/core/terrain/terrain.h"

#include <Eigen/Geometry>
#include <cmath>

namespace kleg {
namespace {

/// The frame as a function of the slope g = (p, q) = ∇h, with its partial
/// derivatives with respect to p and q. The same layout as SurfaceFrame, with
/// g in place of (x, y): dR = {∂R/∂p, ∂R/∂q}, d2R = {∂²R/∂p², ∂²R/∂p∂q, ∂²R/∂q²}.
///
/// With u = (1 + p²)^(−1/2) and w = (1 + p² + q²)^(−1/2):
///   t1 = u (1, 0, p)          n = w m, m = (−p, −q, 1)          t2 = n × t1
///   ∂t1/∂p = u³ (−p, 0, 1)    ∂²t1/∂p² = u⁵ (2p² − 1, 0, −3p)   (t1 does not depend on q)
///   ∂w/∂g_i = −g_i w³         ∂²w/∂g_i∂g_j = (3 g_i g_j w² − δ_ij) w³
///   ∂n/∂g_i = (∂w/∂g_i) m + w ∂m/∂g_i
///   ∂²n/∂g_i∂g_j = (∂²w/∂g_i∂g_j) m + (∂w/∂g_i) ∂m/∂g_j + (∂w/∂g_j) ∂m/∂g_i   (m is linear in g)
/// and t2 follows by the product rule of the cross product.
SurfaceFrame frameOfSlope(const Eigen::Vector2d& g) {
  const double p = g.x();
  const double q = g.y();
  const double u = 1.0 / std::sqrt(1.0 + p * p);
  const double w = 1.0 / std::sqrt(1.0 + p * p + q * q);
  const double u3 = u * u * u;
  const double u5 = u3 * u * u;
  const double w3 = w * w * w;

  const Eigen::Vector3d t1 = u * Eigen::Vector3d(1.0, 0.0, p);
  const std::array<Eigen::Vector3d, 2> dt1{u3 * Eigen::Vector3d(-p, 0.0, 1.0), Eigen::Vector3d::Zero()};
  const std::array<Eigen::Vector3d, 3> d2t1{u5 * Eigen::Vector3d(2.0 * p * p - 1.0, 0.0, -3.0 * p),
                                            Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

  const Eigen::Vector3d m(-p, -q, 1.0);
  const std::array<Eigen::Vector3d, 2> dm{Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Vector3d(0.0, -1.0, 0.0)};
  const std::array<double, 2> dw{-p * w3, -q * w3};
  const Eigen::Vector3d n = w * m;
  std::array<Eigen::Vector3d, 2> dn;
  for (int i = 0; i < 2; ++i) dn[i] = dw[i] * m + w * dm[i];

  const Eigen::Vector3d t2 = n.cross(t1);
  std::array<Eigen::Vector3d, 2> dt2;
  for (int i = 0; i < 2; ++i) dt2[i] = dn[i].cross(t1) + n.cross(dt1[i]);

  SurfaceFrame f;
  f.R << t1, t2, n;
  for (int i = 0; i < 2; ++i) f.dR[i] << dt1[i], dt2[i], dn[i];

  // Second derivatives, (i, j) = (0, 0), (0, 1), (1, 1) stored at i + j.
  for (int i = 0; i < 2; ++i) {
    for (int j = i; j < 2; ++j) {
      const double d2w = (3.0 * g[i] * g[j] * w * w - (i == j ? 1.0 : 0.0)) * w3;
      const Eigen::Vector3d d2n = d2w * m + dw[i] * dm[j] + dw[j] * dm[i];
      const Eigen::Vector3d d2t2 =
          d2n.cross(t1) + dn[i].cross(dt1[j]) + dn[j].cross(dt1[i]) + n.cross(d2t1[i + j]);
      f.d2R[i + j] << d2t1[i + j], d2t2, d2n;
    }
  }
  return f;
}

}  // namespace

/// The chain rule through g = ∇h, with ∂g_i/∂x_k = h_ik and ∂²g_i/∂x_k∂x_l = h_ikl:
///   ∂R/∂x_k        = Σ_i ∂R/∂g_i h_ik
///   ∂²R/∂x_k∂x_l   = Σ_ij ∂²R/∂g_i∂g_j h_ik h_jl + Σ_i ∂R/∂g_i h_ikl
/// A third derivative h_ikl depends only on how many of i, k, l are y, which is
/// its index in thirdDerivatives() = (h_xxx, h_xxy, h_xyy, h_yyy).
bool Terrain::isLevel() const { return hasConstantNormal() && frame(0.0, 0.0).R.col(2) == Eigen::Vector3d::UnitZ(); }

SurfaceFrame Terrain::frame(double x, double y) const {
  const Eigen::Vector2d g = gradient(x, y);
  const Eigen::Matrix2d H = hessian(x, y);
  const Eigen::Vector4d T = thirdDerivatives(x, y);
  const SurfaceFrame of_slope = frameOfSlope(g);

  SurfaceFrame f;
  f.R = of_slope.R;
  for (int k = 0; k < 2; ++k) f.dR[k] = of_slope.dR[0] * H(0, k) + of_slope.dR[1] * H(1, k);
  for (int k = 0; k < 2; ++k) {
    for (int l = k; l < 2; ++l) {
      Eigen::Matrix3d d2 = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 2; ++i) {
        d2 += of_slope.dR[i] * T[i + k + l];
        for (int j = 0; j < 2; ++j) d2 += of_slope.d2R[i + j] * (H(i, k) * H(j, l));
      }
      f.d2R[k + l] = d2;
    }
  }
  return f;
}

}  // namespace kleg
