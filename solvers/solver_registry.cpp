#include "kleg/solvers/solver_registry.h"

#include "kleg/solvers/backends.h"

namespace kleg {

SolverRegistry::SolverRegistry() { registerBuiltinSolvers(*this); }

SolverRegistry& SolverRegistry::instance() {
  static SolverRegistry registry;
  return registry;
}

void SolverRegistry::add(const std::string& name, std::function<std::unique_ptr<Solver>()> factory) {
  factories_[name] = std::move(factory);
}

std::unique_ptr<Solver> SolverRegistry::create(const std::string& name) const {
  const auto found = factories_.find(name);
  return found == factories_.end() ? nullptr : found->second();
}

std::vector<std::string> SolverRegistry::names() const {
  std::vector<std::string> list;
  for (const auto& entry : factories_) list.push_back(entry.first);
  return list;
}

}  // namespace kleg
