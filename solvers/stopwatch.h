#pragma once
/// The clock of one solve: wall time since the solve began and, within it,
/// the time spent in kleg's own evaluations of the Problem, which
/// SolverResult reports as `seconds` and `evaluation_seconds`.

#include <chrono>

namespace kleg {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts the solve's clock.
  Stopwatch() : start_(Clock::now()) {}

  /// [s] since construction.
  double seconds() const { return since(start_); }
  /// [s] inside time() so far.
  double evaluationSeconds() const { return evaluation_seconds_; }

  /// Runs `evaluate` as evaluation time and returns its result.
  template <typename Evaluate>
  auto time(Evaluate&& evaluate) {
    const Clock::time_point begin = Clock::now();
    auto result = evaluate();
    evaluation_seconds_ += since(begin);
    return result;
  }

 private:
  static double since(Clock::time_point begin) { return std::chrono::duration<double>(Clock::now() - begin).count(); }

  Clock::time_point start_;
  double evaluation_seconds_ = 0.0;
};

}  // namespace kleg
