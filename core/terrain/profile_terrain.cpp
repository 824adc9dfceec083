#include "kleg/core/terrain/profile_terrain.h"

namespace kleg {

double ProfileTerrain::height(double x, double) const { return profile(x).value; }

Eigen::Vector2d ProfileTerrain::gradient(double x, double) const { return {profile(x).d1, 0.0}; }

Eigen::Matrix2d ProfileTerrain::hessian(double x, double) const {
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  H(0, 0) = profile(x).d2;
  return H;
}

Eigen::Vector4d ProfileTerrain::thirdDerivatives(double x, double) const { return {profile(x).d3, 0.0, 0.0, 0.0}; }

}  // namespace kleg
