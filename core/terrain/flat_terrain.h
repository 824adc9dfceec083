#pragma once
/// Level ground: h(x, y) = height.

#include <memory>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/level_pieces.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

class FlatTerrain : public Terrain {
 public:
  explicit FlatTerrain(double height = 0.0) : height_(height) {}

  /// {type: flat, height (0)}.
  static std::unique_ptr<Terrain> fromConfig(const ConfigNode& node);

  std::string type() const override { return "flat"; }
  double height(double x, double y) const override;
  Eigen::Vector2d gradient(double x, double y) const override;
  Eigen::Matrix2d hessian(double x, double y) const override;
  Eigen::Vector4d thirdDerivatives(double x, double y) const override;
  bool hasConstantNormal() const override { return true; }
  LevelPieces levelPieces() const { return {{}, {height_}}; }

 private:
  double height_;  ///< [m]
};

}  // namespace kleg
