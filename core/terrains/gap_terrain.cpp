#include "kleg/core/terrains/gap_terrain.h"

namespace kleg {

std::unique_ptr<Terrain> GapTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "width"});
  return std::make_unique<GapTerrain>(node["x"].asNumber(), node["width"].positive());
}

double GapTerrain::height(double, double) const { return 0.0; }
Eigen::Vector2d GapTerrain::gradient(double, double) const { return Eigen::Vector2d::Zero(); }
Eigen::Matrix2d GapTerrain::hessian(double, double) const { return Eigen::Matrix2d::Zero(); }
Eigen::Vector4d GapTerrain::thirdDerivatives(double, double) const { return Eigen::Vector4d::Zero(); }

bool GapTerrain::footholdAllowed(double x, double) const { return x < start_ || x > start_ + width_; }

}  // namespace kleg
