#pragma once
/// robot.legs[i].name, read alike for a robot written by hand and one from its URDF.

#include <string>

#include "kleg/core/input/config_node.h"

namespace kleg {

/// The leg's name, or "leg<index>" when not given: 1 to limits::kLegName
/// ASCII letters, digits, '_', '.' or '-'; else InputError at the name.
std::string legName(const ConfigNode& leg, std::size_t index);

}  // namespace kleg
