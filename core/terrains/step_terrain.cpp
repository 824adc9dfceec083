#include "kleg/core/terrains/step_terrain.h"

#include "kleg/core/terrains/smooth_edge.h"

namespace kleg {

std::unique_ptr<Terrain> StepTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "height"});
  return std::make_unique<StepTerrain>(node["x"].asNumber(), node["height"].asNumber());
}

double StepTerrain::height(double x, double) const {
  return step_height_ * smoothUnitStep(x - edge_).value;
}

Eigen::Vector2d StepTerrain::gradient(double x, double) const {
  return {step_height_ * smoothUnitStep(x - edge_).d1, 0.0};
}

Eigen::Matrix2d StepTerrain::hessian(double x, double) const {
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  H(0, 0) = step_height_ * smoothUnitStep(x - edge_).d2;
  return H;
}

Eigen::Vector4d StepTerrain::thirdDerivatives(double x, double) const {
  return {step_height_ * smoothUnitStep(x - edge_).d3, 0.0, 0.0, 0.0};
}

}  // namespace kleg
