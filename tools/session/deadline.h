#pragma once
/// The run's one deadline: solver.time_limit counted from the start of the
/// program. The terrain pass, the solve and the figures each get what remains.

#include <chrono>
#include <limits>
#include <string>

namespace kleg::session {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  Deadline() = default;  ///< none
  /// `time_limit` counted from the start of the program.
  explicit Deadline(double time_limit);
  /// `time_limit` counted from `start`: a program that plans many times.
  Deadline(double time_limit, Clock::time_point start);

  double limit() const { return limit_; }  ///< [s], infinite for none
  double remaining() const;                ///< [s], infinite for none
  /// solver.time_limit for the solve: what remains, but positive.
  double solverLimit() const;

 private:
  double limit_ = std::numeric_limits<double>::infinity();
  Clock::time_point start_ = programStart();
  static Clock::time_point programStart();
};

/// "0.25 s": a duration in a message, to three digits.
std::string secondsText(double seconds);

}  // namespace kleg::session
