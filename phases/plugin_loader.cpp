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
  static std::set<void*> libraries;  // one file under two names registers once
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
  if (!libraries.insert(library).second) {
    dlclose(library);
    loaded.insert(path);
    return;
  }
  PhaseRegistry& registry = PhaseRegistry::instance();
  registry.registering_ = path;
  try {
    entry(registry);
  } catch (const std::exception& e) {
    registry.registering_.clear();
    throw InputError(where, "plugins", "phase plugin '" + path + "' failed to register its phase types: " + e.what());
  } catch (...) {
    registry.registering_.clear();
    throw InputError(where, "plugins", "phase plugin '" + path + "' threw while registering its phase types");
  }
  registry.registering_.clear();
  loaded.insert(path);
}

void loadPhasePlugin(const std::string& path, const ConfigNode& where) {
  loadPhasePlugin(path, where.where());
}

}  // namespace kleg
