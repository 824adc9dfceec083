#pragma once
/// The solvers a side-by-side benchmark compares unless told otherwise:
/// Ipopt, the baseline, and kleg-ipm, those of them this build has.

#include <string>
#include <vector>

#include "kleg/solvers/solver_registry.h"

namespace kleg::bench {

inline std::vector<std::string> defaultSolvers() {
  std::vector<std::string> names;
  for (const std::string& name : {"ipopt", "kleg-ipm"})
    for (const std::string& built : solverNames())
      if (built == name) names.push_back(name);
  return names;
}

}  // namespace kleg::bench
