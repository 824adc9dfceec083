#include "kleg/core/modules/module_library.h"

#include <dlfcn.h>
#include <link.h>

#include <map>
#include <mutex>

namespace kleg {
namespace {

/// The folder of the library this function is in (libkleg_core), with its
/// trailing slash; "" when the loader cannot say, or when core is linked
/// into the program itself (kleg's command line), whose run path leads to
/// kleg's libraries.
std::string ownFolder() {
  Dl_info info{};
  link_map* object = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&ownFolder), &info, reinterpret_cast<void**>(&object), RTLD_DL_LINKMAP) == 0 ||
      info.dli_fname == nullptr || object == nullptr || object->l_name == nullptr || object->l_name[0] == '\0')
    return "";
  const std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

/// The dynamic loader's last error.
std::string loaderMessage() {
  const char* message = dlerror();
  return message ? message : "unknown error";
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
  // not resolve each other's symbols. From kleg's own folder first; what the
  // loader said there is the reason given when the search by name fails too.
  const std::string folder = ownFolder();
  void* handle = folder.empty() ? nullptr : dlopen((folder + file).c_str(), RTLD_NOW | RTLD_LOCAL);
  std::string why = handle || folder.empty() ? "" : loaderMessage();
  if (handle == nullptr) handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw ModuleError("cannot load " + file + ": " + (why.empty() ? loaderMessage() : why));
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
