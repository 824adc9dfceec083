#pragma once
/// Solver adapters by name. Every backend this build has registers itself
/// here (solvers/CMakeLists.txt generates the registrations from each
/// backend folder's kleg_add_solver line); the command line and programs ask
/// only by name.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kleg/solvers/solver.h"

namespace kleg {

class SolverRegistry {
 public:
  /// The registry, with the built-in backends registered.
  static SolverRegistry& instance();
  void add(const std::string& name, std::function<std::unique_ptr<Solver>()> factory);
  bool has(const std::string& name) const { return factories_.count(name) > 0; }
  /// nullptr for an unknown name.
  std::unique_ptr<Solver> create(const std::string& name) const;
  /// Sorted.
  std::vector<std::string> names() const;

 private:
  SolverRegistry();
  std::map<std::string, std::function<std::unique_ptr<Solver>()>> factories_;
};

/// SolverRegistry::instance().create(name): nullptr for an unknown name.
std::unique_ptr<Solver> makeSolver(const std::string& name);
/// The registered names, sorted: what `kleg list` prints.
std::vector<std::string> solverNames();
bool hasSolver(const std::string& name);

}  // namespace kleg
