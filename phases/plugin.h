#pragma once
/// The entry point a phase plugin exports. In the plugin:
///
///   extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry) {
///     registry.add("my_phase", "what it does", [](const kleg::ConfigNode& node, const kleg::Robot& robot) {...});
///   }
///
/// A plugin adds types; it cannot replace one (a built-in or another
/// plugin's). What its entry point, factories or phases throw is reported
/// naming the plugin, and so is a fault (a signal) in its entry point, which
/// runs once in a throwaway child process before kleg loads the library.

namespace kleg {
class PhaseRegistry;
}

extern "C" {
using RegisterPhasesFunction = void (*)(kleg::PhaseRegistry&);
}

namespace kleg {
constexpr const char* kRegisterPhasesSymbol = "kleg_register_phases";
}
