#include "kleg/core/terrain/flat_terrain.h"

#include "kleg/core/input/limits.h"

namespace kleg {

std::unique_ptr<Terrain> FlatTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "height"});
  return std::make_unique<FlatTerrain>(node.has("height") ? node["height"].magnitude(limits::kCoordinate, "m") : 0.0);
}

double FlatTerrain::height(double, double) const { return height_; }
Eigen::Vector2d FlatTerrain::gradient(double, double) const { return Eigen::Vector2d::Zero(); }
Eigen::Matrix2d FlatTerrain::hessian(double, double) const { return Eigen::Matrix2d::Zero(); }
Eigen::Vector4d FlatTerrain::thirdDerivatives(double, double) const { return Eigen::Vector4d::Zero(); }

}  // namespace kleg
