#include "kleg/solvers/progress.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace kleg {

ProgressPrinter::ProgressPrinter(const SolverOptions& options, const std::string& solver)
    : out_(options.log ? options.log : &std::cout), enabled_(options.verbose), solver_(solver) {}

void ProgressPrinter::iteration(const IterationInfo& info) {
  if (!enabled_) return;
  char line[160];
  if (printed_++ % 20 == 0) {
    std::snprintf(line, sizeof line, "%-12s %5s %15s %11s %11s %9s\n", solver_.c_str(), "iter", "objective",
                  "violation", "optimality", "time[s]");
    *out_ << line;
  }
  char optimality[16] = "-";
  if (!std::isnan(info.optimality)) std::snprintf(optimality, sizeof optimality, "%.3e", info.optimality);
  std::snprintf(line, sizeof line, "%-12s %5d %15.8e %11.3e %11s %9.4f\n", "", info.iteration, info.objective,
                info.violation, optimality, info.seconds);
  *out_ << line << std::flush;
}

}  // namespace kleg
