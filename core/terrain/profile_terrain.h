#pragma once
/// A terrain whose height varies along x only, h(x, y) = p(x): steps, slopes
/// and stairs. A subclass gives p and its first three derivatives; the
/// gradient, Hessian and third derivatives of h follow from them here.

#include "kleg/core/terrain/terrain.h"
#include "kleg/core/terrain/smooth_edge.h"

namespace kleg {

class ProfileTerrain : public Terrain {
 public:
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  Eigen::Matrix2d hessian(double x, double y) const override;
  Eigen::Vector4d thirdDerivatives(double x, double y) const override;

 protected:
  /// p(x) and dp/dx, d²p/dx², d³p/dx³.
  virtual EdgeProfile profile(double x) const = 0;
};

}  // namespace kleg
