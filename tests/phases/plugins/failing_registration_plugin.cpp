/// A plugin whose entry point throws: the loader must name the plugin
/// (tests/phases/test_plugins.cpp).
#include <stdexcept>

#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"

extern "C" void kleg_register_phases(kleg::PhaseRegistry&) {
  throw std::runtime_error("this plugin cannot register");
}
