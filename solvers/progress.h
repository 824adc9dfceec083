#pragma once
/// The per-iteration progress line all adapters print, so runs compare.

#include <ostream>

#include "kleg/solvers/solver.h"

namespace kleg {

class ProgressPrinter {
 public:
  ProgressPrinter(const SolverOptions& options, const std::string& solver);
  void iteration(const IterationInfo& info);

 private:
  std::ostream* out_;
  bool enabled_;
  std::string solver_;
  int printed_ = 0;
};

}  // namespace kleg
