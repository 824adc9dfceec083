#pragma once
/// An incline that starts at x = start: h = 0 before it and grade·(x′ − start)
/// after it (grade is rise over run, negative downhill). The kink is smoothed
/// over kEdgeSmoothingWidth (smoothRamp), so h is C³ and is exact outside
/// that band.

#include <memory>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/profile_terrain.h"

namespace kleg {

class SlopeTerrain : public ProfileTerrain {
 public:
  SlopeTerrain(double start, double grade) : start_(start), grade_(grade) {}

  /// {type: slope, x, grade}.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "slope"; }

 private:
  EdgeProfile profile(double x) const override;

  double start_;  ///< x where the incline begins [m]
  double grade_;  ///< dh/dx on the incline [m/m]
};

}  // namespace kleg
