#include "kleg/core/terrains/slope_terrain.h"

#include "kleg/core/terrains/smooth_edge.h"

namespace kleg {

std::unique_ptr<Terrain> SlopeTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "grade"});
  return std::make_unique<SlopeTerrain>(node["x"].asNumber(), node["grade"].asNumber());
}

double SlopeTerrain::height(double x, double) const { return grade_ * smoothRamp(x - start_).value; }

Eigen::Vector2d SlopeTerrain::gradient(double x, double) const {
  return {grade_ * smoothRamp(x - start_).d1, 0.0};
}

Eigen::Matrix2d SlopeTerrain::hessian(double x, double) const {
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  H(0, 0) = grade_ * smoothRamp(x - start_).d2;
  return H;
}

Eigen::Vector4d SlopeTerrain::thirdDerivatives(double x, double) const {
  return {grade_ * smoothRamp(x - start_).d3, 0.0, 0.0, 0.0};
}

}  // namespace kleg
