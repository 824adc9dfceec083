#pragma once
/// A whole scenario: the sections core parses into plain structs
/// (parseScenario), the phase plugins it lists, and its gait built from the
/// phase registry. The entry point for the command line and for programs.

#include <string>
#include <vector>

#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// Validates and loads a scenario; throws InputError on any bad input.
Scenario loadScenario(const ConfigNode& root);
/// Reads the file and loads it, applying "key=value" overrides first.
Scenario loadScenarioFile(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace kleg
