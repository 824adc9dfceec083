#pragma once
/// The `gait` section of a scenario: Δt and the phases, written out
/// (`phases`) or generated from a named pattern (`pattern`).

#include "kleg/core/input/config_node.h"
#include "kleg/core/scenario/robot.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// Validates the gait section: exactly one of phases/pattern, every duration
/// a whole multiple of dt (the error names the phase), and the problem the
/// gait makes under `model` within the variable limit.
Gait buildGait(const ConfigNode& gait, const Robot& robot, Model model = Model::centroidal);

/// Loads a shared library of phase types through its exported
/// `kleg_register_phases`. Errors name `where` (the `plugins` entry or
/// --plugin) and the library: one that cannot be loaded, has no entry point,
/// throws from it or registers a type that exists already (built in or from
/// another plugin), or faults in it: the entry point runs in a throwaway
/// child process first, and a library whose child dies there (or exits) is
/// never loaded. The same file under a second name registers once.
void loadPhasePlugin(const std::string& path, const ConfigNode& where);
void loadPhasePlugin(const std::string& path, const SourceLocation& where);

}  // namespace kleg
