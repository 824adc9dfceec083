#include "kleg/core/solve/solver_result.h"

#include <cstdio>

namespace kleg {

bool SolverResult::usable() const { return x.size() > 0 && x.allFinite(); }

std::string SolverResult::brief() const {
  char text[256];
  std::snprintf(text, sizeof text, "%s: %s after %d iterations in %.3f s, objective %.10g, max violation %.3e",
                solver.c_str(), statusName(status), iterations, seconds, objective, max_violation);
  return text;
}

std::string SolverResult::fullReport() const {
  char text[768];
  const double share = seconds > 0.0 ? 100.0 * evaluation_seconds / seconds : 0.0;
  std::snprintf(text, sizeof text,
                "solver            %s\n"
                "status            %s%s\n"
                "message           %s\n"
                "iterations        %d\n"
                "solve seconds     %.6f\n"
                "evaluations       %.6f s (%.1f %% of the solve)\n"
                "objective         %.12g\n"
                "max violation     %.3e\n"
                "variables         %d\n",
                solver.c_str(), statusName(status), usable() ? "" : " (no usable solution)", message.c_str(),
                iterations, seconds, evaluation_seconds, share, objective, max_violation, static_cast<int>(x.size()));
  return text;
}

}  // namespace kleg
