#pragma once
/// Solver adapters by name. Each backend that is built registers itself here;
/// the command line and the library ask only by name.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kleg/solvers/solver.h"

namespace kleg {

class SolverRegistry {
 public:
  static SolverRegistry& instance();
  void add(const std::string& name, std::function<std::unique_ptr<Solver>()> factory);
  bool has(const std::string& name) const { return factories_.count(name) > 0; }
  /// nullptr for an unknown name.
  std::unique_ptr<Solver> create(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  SolverRegistry();
  std::map<std::string, std::function<std::unique_ptr<Solver>()>> factories_;
};

}  // namespace kleg
