#pragma once
/// robot.legs, read alike for a robot written by hand and one from its URDF:
/// the list's bounds and each leg's name.

#include <cstddef>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"

namespace kleg {

/// The leg's name, or "leg<index>" when not given: 1 to limits::kLegName
/// ASCII letters, digits, '_', '.' or '-'; else InputError at the name.
std::string legName(const ConfigNode& leg, std::size_t index);

/// InputError at robot.legs unless it has 1 to limits::kLegs entries.
void checkLegCount(const ConfigNode& legs);

/// InputError at robot.legs[index].name when `name` is in `earlier`.
void checkLegNameUnused(const ConfigNode& legs, std::size_t index, const std::string& name,
                        const std::vector<std::string>& earlier);

/// Every entry of robot.legs read by `read(entry, index)` into a leg with a
/// `name`, after checkLegCount, each name checked by checkLegNameUnused.
template <class Read>
auto loadLegList(const ConfigNode& legs, Read read) -> std::vector<decltype(read(legs[0], std::size_t{0}))> {
  checkLegCount(legs);
  std::vector<decltype(read(legs[0], std::size_t{0}))> list;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    list.push_back(read(legs[i], i));
    checkLegNameUnused(legs, i, list.back().name, names);
    names.push_back(list.back().name);
  }
  return list;
}

}  // namespace kleg
