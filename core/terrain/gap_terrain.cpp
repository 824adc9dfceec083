#include "kleg/core/terrain/gap_terrain.h"

#include "kleg/core/input/limits.h"

namespace kleg {

std::unique_ptr<Terrain> GapTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "width"});
  return std::make_unique<GapTerrain>(node["x"].magnitude(limits::kCoordinate, "m"),
                                      node["width"].positive(limits::kCoordinate, "m"));
}

bool GapTerrain::footholdAllowed(double x, double) const { return x < start_ || x > start_ + width_; }

}  // namespace kleg
