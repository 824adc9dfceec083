/// Phase plugins: a shared library exporting
///   extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry);
/// which adds its phase types. The library stays loaded for the process.

#include <dlfcn.h>

#include <set>

#include "kleg/phases/gait_builder.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"

namespace kleg {

void loadPhasePlugin(const std::string& path, const SourceLocation& where) {
  static std::set<std::string> loaded;
  if (loaded.count(path)) return;
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw InputError(where, "plugins", "cannot load phase plugin '" + path + "': " + (why ? why : "unknown error"));
  }
  auto* entry = reinterpret_cast<RegisterPhasesFunction>(dlsym(library, kRegisterPhasesSymbol));
  if (entry == nullptr) {
    dlclose(library);
    throw InputError(where, "plugins",
                     "'" + path + "' is not a kleg phase plugin: it has no " + kRegisterPhasesSymbol + " function");
  }
  entry(PhaseRegistry::instance());
  loaded.insert(path);
}

void loadPhasePlugin(const std::string& path, const ConfigNode& where) {
  loadPhasePlugin(path, where.where());
}

}  // namespace kleg
