#include "kleg/tools/session/deadline.h"

#include <algorithm>
#include <cstdio>

namespace kleg::session {
namespace {

/// The run starts when the program does: loading counts against the time limit.
const std::chrono::steady_clock::time_point kStart = std::chrono::steady_clock::now();

/// [s] what a phase whose time is up still gets, since its limit must be
/// positive: it stops at its first check.
constexpr double kLeastTime = 1e-6;

}  // namespace

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", seconds);
  return text;
}

Deadline::Clock::time_point Deadline::programStart() { return kStart; }

Deadline::Deadline(double time_limit) : limit_(time_limit) {}

Deadline::Deadline(double time_limit, Clock::time_point start) : limit_(time_limit), start_(start) {}

double Deadline::remaining() const {
  return limit_ - std::chrono::duration<double>(Clock::now() - start_).count();
}

double Deadline::solverLimit() const { return std::max(remaining(), kLeastTime); }

}  // namespace kleg::session
