#include "kleg/core/terrain/level_pieces.h"

#include <algorithm>
#include <typeinfo>

#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/stairs_terrain.h"
#include "kleg/core/terrain/step_terrain.h"

namespace kleg {

double LevelPieces::height(double x) const {
  const auto after = std::upper_bound(edges.begin(), edges.end(), x);
  return heights[static_cast<std::size_t>(after - edges.begin())];
}

std::optional<LevelPieces> levelPiecesOf(const Terrain& terrain) {
  // Exactly these types: a subclass (a gap is flat ground refusing footholds) may be more than its pieces.
  if (typeid(terrain) == typeid(FlatTerrain)) return static_cast<const FlatTerrain&>(terrain).levelPieces();
  if (typeid(terrain) == typeid(StepTerrain)) return static_cast<const StepTerrain&>(terrain).levelPieces();
  if (typeid(terrain) == typeid(StairsTerrain)) return static_cast<const StairsTerrain&>(terrain).levelPieces();
  return std::nullopt;
}

}  // namespace kleg
