#pragma once
/// A gap across the path: the ground stays at height 0 (the body may pass
/// over it and the NLP sees a plane), but no foot may stand with
/// start ≤ S^x ≤ start + width.

#include <memory>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/flat_terrain.h"

namespace kleg {

class GapTerrain : public FlatTerrain {
 public:
  GapTerrain(double start, double width) : FlatTerrain(0.0), start_(start), width_(width) {}

  /// {type: gap, x, width}, width > 0.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "gap"; }
  bool footholdAllowed(double x, double y) const override;
  bool refusesFootholds() const override { return true; }

 private:
  double start_;  ///< x of the near edge [m]
  double width_;  ///< extent in x [m]
};

}  // namespace kleg
