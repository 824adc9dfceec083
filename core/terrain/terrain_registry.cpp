#include "kleg/core/terrain/terrain_registry.h"

#include <stdexcept>
#include <utility>

#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/gap_terrain.h"
#include "kleg/core/terrain/heightmap_terrain.h"
#include "kleg/core/terrain/rough_terrain.h"
#include "kleg/core/terrain/slope_terrain.h"
#include "kleg/core/terrain/stairs_terrain.h"
#include "kleg/core/terrain/step_terrain.h"
#include "kleg/core/terrain/stones_terrain.h"

namespace kleg {
namespace {

using Registry = std::vector<std::pair<std::string, TerrainFactory>>;

/// Built-ins are listed here rather than registering themselves from static
/// initialisers, which a static library would drop at link time.
Registry& registry() {
  static Registry entries{
      {"flat", &FlatTerrain::fromConfig},     {"slope", &SlopeTerrain::fromConfig},
      {"step", &StepTerrain::fromConfig},     {"stairs", &StairsTerrain::fromConfig},
      {"gap", &GapTerrain::fromConfig},       {"rough", &RoughTerrain::fromConfig},
      {"heightmap", &HeightmapTerrain::fromConfig}, {"stones", &StonesTerrain::fromConfig},
  };
  return entries;
}

const TerrainFactory* find(const std::string& type) {
  for (const auto& [name, factory] : registry())
    if (name == type) return &factory;
  return nullptr;
}

}  // namespace

void registerTerrain(const std::string& type, TerrainFactory factory) {
  if (type.empty() || !factory) throw std::logic_error("registerTerrain: a name and a factory are needed");
  if (find(type) != nullptr) throw std::logic_error("terrain type '" + type + "' is registered twice");
  registry().emplace_back(type, std::move(factory));
}

std::vector<std::string> terrainTypes() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::unique_ptr<Terrain> makeTerrain(const ConfigNode& terrain_node) {
  if (!terrain_node.isMap()) terrain_node.fail("must be a mapping with a type, e.g. {type: flat}");
  const ConfigNode type_node = terrain_node["type"];
  const std::string type = type_node.asText();
  const TerrainFactory* factory = find(type);
  if (factory == nullptr) {
    std::string known;
    for (const std::string& name : terrainTypes()) known += (known.empty() ? "" : ", ") + name;
    type_node.fail("unknown terrain type '" + type + "' (known: " + known + ")");
  }
  std::unique_ptr<Terrain> terrain = (*factory)(terrain_node);
  if (!terrain) throw std::logic_error("the factory of terrain type '" + type + "' made nothing");
  return terrain;
}

std::unique_ptr<Terrain> makeFlatTerrain(double height) { return std::make_unique<FlatTerrain>(height); }

}  // namespace kleg
