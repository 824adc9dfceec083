#include "kleg/core/solve/solver_options.h"

#include <cmath>
#include <cstdio>

namespace kleg {

std::string SolverOptions::validate() const {
  if (name.empty()) return "name: must not be empty";
  if (max_iterations <= 0) return "max_iterations: must be positive";
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return "tolerance: must be positive and finite";
  if (tolerance < kMinTolerance) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "tolerance: must be at least %g, not %g: a double carries about 16 digits and the rows' values "
                  "are of order 1e2, so a tighter stop cannot be verified",
                  kMinTolerance, tolerance);
    return why;
  }
  if (!(time_limit > 0.0)) return "time_limit: must be positive";
  if (!warm_start.empty() && warm_start != "point_mass" && warm_start != "drawn")
    return "warm_start: must be 'point_mass' or 'drawn' (or left out), not '" + warm_start + "'";
  return "";
}

}  // namespace kleg
