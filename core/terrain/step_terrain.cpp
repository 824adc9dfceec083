#include "kleg/core/terrain/step_terrain.h"

#include "kleg/core/input/limits.h"

namespace kleg {

std::unique_ptr<Terrain> StepTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "height"});
  return std::make_unique<StepTerrain>(node["x"].magnitude(limits::kCoordinate, "m"),
                                       node["height"].magnitude(limits::kCoordinate, "m"));
}

EdgeProfile StepTerrain::profile(double x) const {
  return step_height_ * smoothUnitStep(x - edge_);
}

}  // namespace kleg
