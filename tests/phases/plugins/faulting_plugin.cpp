/// A plugin whose entry point writes through a null pointer: kleg must name
/// the plugin and exit 2, not die of the fault (tests/phases/test_plugins.cpp).
#include "kleg/phases/plugin.h"

namespace {
int* volatile nowhere = nullptr;  // volatile: the compiler cannot see it is null and drop the write
}

extern "C" void kleg_register_phases(kleg::PhaseRegistry&) { *nowhere = 1; }
