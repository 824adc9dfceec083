/// A plugin that tries to register a built-in phase type again: the loader
/// must refuse it naming the plugin and the type (tests/phases/test_plugins.cpp).
#include <memory>

#include "kleg/phases/flight_phase.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"

extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry) {
  registry.add("stance", "a stance that is a flight",
               [](const kleg::ConfigNode& node, const kleg::Robot&) -> std::unique_ptr<kleg::Phase> {
                 return std::make_unique<kleg::FlightPhase>(kleg::phaseDuration(node));
               });
}
