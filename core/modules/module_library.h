#pragma once
/// kleg's own libraries that carry a heavy backend (a solver adapter and
/// Ipopt, Ceres or NLopt behind it; OMPL; Pinocchio; MuJoCo) are opened when
/// first used rather than at start, so a process maps only what it runs:
/// `kleg --version` maps none of them, `kleg plan --solver ipopt` Ipopt alone.
/// Each such library exports `extern "C"` entry points that make its objects
/// behind an interface the caller already knows.

#include <stdexcept>
#include <string>

namespace kleg {

/// A module that cannot be opened, or lacks its entry point: the message
/// names the file and says what the dynamic loader said.
class ModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The address of `symbol` in the library `file` (a file name, e.g.
/// "libkleg_solver_ipopt.so.0"), opened once for the process: from the
/// folder libkleg_core is in, where kleg installs its libraries, else by the
/// dynamic loader's search (for a program with core linked in, along its
/// run path). Thread-safe. Throws ModuleError.
void* moduleSymbol(const std::string& file, const std::string& symbol);

/// Makes moduleSymbol(file, symbol) answer `address` without opening
/// anything: for a program that has the module's code linked in (a static
/// build, such as the fuzzers', or kleg-ipm in the kleg program). Thread-safe.
void provideModuleSymbol(const std::string& file, const std::string& symbol, void* address);

/// moduleSymbol as the function type the entry point has.
template <class Function>
Function* moduleFunction(const std::string& file, const std::string& symbol) {
  return reinterpret_cast<Function*>(moduleSymbol(file, symbol));
}

}  // namespace kleg
