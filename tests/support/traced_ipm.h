#pragma once
/// kleg-ipm's method run quietly on a Problem from its own start, with the
/// trace of its iterations kept: for the tests of its steps and its start.

#include "kleg/core/nlp/problem.h"
#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/ipm/interior_point.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/iteration_trace.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg::test {

struct TracedSolve {
  BackendEnd end;
  IterationTrace trace;
};

inline TracedSolve solveTraced(const Problem& problem, const IpmOptions& ipm = {}, double tolerance = 1e-8,
                               int max_iterations = SolverOptions{}.max_iterations) {
  SolverOptions options;
  options.verbose = false;
  options.tolerance = tolerance;
  options.max_iterations = max_iterations;
  ProgressPrinter progress(options, "kleg-ipm");
  Stopwatch stopwatch;
  EvaluationFailure failure;
  InteriorPoint method(problem, options, ipm, progress, stopwatch, failure);
  TracedSolve run;
  method.keepTrace(&run.trace);
  run.end = method.run(nullptr, nullptr);
  return run;
}

}  // namespace kleg::test
