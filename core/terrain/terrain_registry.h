#pragma once
/// Terrain types by name, as `environment.terrain.type` selects them. The
/// built-in types are always registered; a plugin may add
/// its own with registerTerrain. Each factory validates its own keys (unknown
/// keys, required keys, value ranges) and throws InputError.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// Builds a terrain from its scenario node (the mapping with `type`).
using TerrainFactory = std::function<std::unique_ptr<Terrain>(const ConfigNode& node)>;

/// Adds a terrain type. A name that is already registered is a
/// std::logic_error (a programming mistake, not bad input).
void registerTerrain(const std::string& type, TerrainFactory factory);

/// The registered type names, built-ins first in the order of docs/scenario.md (for `kleg list`).
std::vector<std::string> terrainTypes();

/// The terrain that `terrain_node` describes, e.g. {type: step, x: 0.5,
/// height: 0.1}. An unknown or missing type is an InputError that lists the
/// known ones.
std::unique_ptr<Terrain> makeTerrain(const ConfigNode& terrain_node);

/// Level ground at `height` [m]: the terrain when the scenario gives none.
std::unique_ptr<Terrain> makeFlatTerrain(double height = 0.0);

}  // namespace kleg
