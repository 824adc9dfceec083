#pragma once
/// A single step at x = edge: h = 0 before it and `height` after it (negative
/// for a step down). The edge is smoothed over kEdgeSmoothingWidth
/// (smoothUnitStep), so h is C³ and exact outside that band.

#include <memory>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/level_pieces.h"
#include "kleg/core/terrain/profile_terrain.h"

namespace kleg {

class StepTerrain : public ProfileTerrain {
 public:
  StepTerrain(double edge, double step_height) : edge_(edge), step_height_(step_height) {}

  /// {type: step, x, height}.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "step"; }
  LevelPieces levelPieces() const { return {{edge_}, {0.0, step_height_}}; }

 private:
  EdgeProfile profile(double x) const override;

  double edge_;         ///< x of the edge [m]
  double step_height_;  ///< height after the edge [m]
};

}  // namespace kleg
