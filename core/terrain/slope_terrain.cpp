#include "kleg/core/terrain/slope_terrain.h"

#include "kleg/core/input/limits.h"

namespace kleg {

std::unique_ptr<Terrain> SlopeTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "grade"});
  return std::make_unique<SlopeTerrain>(node["x"].magnitude(limits::kCoordinate, "m"),
                                        node["grade"].magnitude(limits::kGrade, ""));
}

EdgeProfile SlopeTerrain::profile(double x) const {
  return grade_ * smoothRamp(x - start_);
}

}  // namespace kleg
