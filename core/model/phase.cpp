#include "kleg/core/model/phase.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace kleg {

int wholeIntervals(double duration, double dt) {
  const double ratio = duration / dt;
  if (!(ratio < static_cast<double>(std::numeric_limits<int>::max()))) return -1;  // also NaN
  const double rounded = std::round(ratio);
  if (rounded < 1.0 || std::abs(ratio - rounded) > 1e-9 * rounded) return -1;
  return static_cast<int>(rounded);
}

int Phase::intervalCount(double dt) const { return wholeIntervals(duration_, dt); }

std::string Phase::describe() const {
  char text[64];
  std::snprintf(text, sizeof text, "%s %.3g s", type().c_str(), duration_);
  return text;
}

void Phase::addExtraBlocks(const PhaseSpan&, ProblemBuilder&) const {}

}  // namespace kleg
