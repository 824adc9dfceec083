#pragma once
/// A flight of `steps` steps going up in +x from x = start: edge j (j = 0 …
/// steps − 1) is at start + j·run and raises the ground by `rise` (negative
/// for stairs down), so every tread is `run` deep and the landing after the
/// last edge is at steps·rise. Each edge is smoothed as a StepTerrain edge.

#include <memory>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/level_pieces.h"
#include "kleg/core/terrain/profile_terrain.h"

namespace kleg {

class StairsTerrain : public ProfileTerrain {
 public:
  /// run must exceed kEdgeSmoothingWidth (so that smoothed edges never
  /// overlap) and steps must be at least 1; otherwise std::invalid_argument.
  StairsTerrain(double start, double rise, double run, int steps);

  /// {type: stairs, x, rise, run, steps}.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "stairs"; }
  /// Edge j at start + j·run, the tread after it at (j + 1)·rise.
  LevelPieces levelPieces() const;

 private:
  EdgeProfile profile(double x) const override;

  double start_;  ///< x of the first edge [m]
  double rise_;   ///< height of each step [m]
  double run_;    ///< depth of each tread [m]
  int steps_;
};

}  // namespace kleg
