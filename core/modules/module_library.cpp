#include "kleg/core/modules/module_library.h"

#include <dlfcn.h>

#include <map>
#include <mutex>

namespace kleg {
namespace {

/// The folder of the library this function is in (libkleg_core), with its
/// trailing slash; "" when the loader cannot say.
std::string ownFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ownFolder), &info) == 0 || info.dli_fname == nullptr) return "";
  const std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

std::mutex& modulesMutex() {
  static std::mutex mutex;
  return mutex;
}

/// (file, symbol) → address, of provideModuleSymbol.
std::map<std::pair<std::string, std::string>, void*>& providedSymbols() {
  static std::map<std::pair<std::string, std::string>, void*> provided;
  return provided;
}

/// Opened libraries stay open for the process: the objects they made may
/// live until exit, and their code with them. Called under modulesMutex().
void* openModule(const std::string& file) {
  static std::map<std::string, void*> opened;
  if (const auto found = opened.find(file); found != opened.end()) return found->second;
  // RTLD_LOCAL: a backend's own dependencies (two Boost versions, say) do
  // not resolve each other's symbols.
  void* handle = dlopen((ownFolder() + file).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const std::string beside = dlerror();
    handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) throw ModuleError("cannot load " + file + ": " + beside);
  }
  opened.emplace(file, handle);
  return handle;
}

}  // namespace

void provideModuleSymbol(const std::string& file, const std::string& symbol, void* address) {
  const std::lock_guard<std::mutex> lock(modulesMutex());
  providedSymbols()[{file, symbol}] = address;
}

void* moduleSymbol(const std::string& file, const std::string& symbol) {
  const std::lock_guard<std::mutex> lock(modulesMutex());
  if (const auto found = providedSymbols().find({file, symbol}); found != providedSymbols().end()) return found->second;
  void* handle = openModule(file);
  dlerror();
  void* address = dlsym(handle, symbol.c_str());
  if (address == nullptr) throw ModuleError(file + " has no entry point " + symbol);
  return address;
}

}  // namespace kleg
