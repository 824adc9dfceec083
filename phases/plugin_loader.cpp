/// Phase plugins: a shared library exporting
///   extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry);
/// which adds its phase types. The library stays loaded for the process.

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <set>

#include "kleg/phases/gait_builder.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"

namespace kleg {
namespace {

/// "SIGSEGV" for 11.
std::string signalName(int signal) {
  const char* abbreviation = sigabbrev_np(signal);
  return abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal);
}

/// Loads the library and runs its entry point in a child process, into the
/// child's copy of the registry, which dies with it, so that a plugin that
/// faults there (a bad pointer, an abort, a sanitizer's report of either)
/// ends the child and not kleg. Returns how the child ended when it did not
/// come back from the entry point: "SIGSEGV", "exit status 1"; "" when it
/// did, or when the entry point threw or the library does not load, which the
/// load in this process then reports in its own words.
std::string faultWhileRegistering(const std::string& path) {
  int returned[2];  // the child writes one byte here once the entry point is done
  if (pipe2(returned, O_CLOEXEC) != 0) return "";  // no child to try it in: the plugin loads untried
  const pid_t child = fork();
  if (child < 0) {
    close(returned[0]);
    close(returned[1]);
    return "";
  }
  if (child == 0) {
    // What the plugin prints, or a sanitizer's report, stays out of kleg's
    // one-line message; the plugin prints it again when it loads for real.
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    auto* entry = library ? reinterpret_cast<RegisterPhasesFunction>(dlsym(library, kRegisterPhasesSymbol)) : nullptr;
    if (entry != nullptr) {
      try {
        entry(PhaseRegistry::instance());
      } catch (...) {  // not a fault: the load in kleg reports it
      }
    }
    const char done = 1;
    _exit(write(returned[1], &done, 1) == 1 ? 0 : 1);
  }
  close(returned[1]);
  char done = 0;
  ssize_t got = 0;
  do got = read(returned[0], &done, 1);
  while (got < 0 && errno == EINTR);
  close(returned[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return "";
  if (got == 1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) return signalName(WTERMSIG(status));
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

void loadPhasePlugin(const std::string& path, const SourceLocation& where) {
  static std::set<std::string> loaded;
  static std::set<void*> libraries;  // one file under two names registers once
  if (loaded.count(path)) return;
  const std::string fault = faultWhileRegistering(path);
  if (!fault.empty())
    throw InputError(where, "plugins", "phase plugin '" + path + "' faulted while registering its phase types (" +
                                           fault + ")");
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
