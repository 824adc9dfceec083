#include "kleg/core/terrain/stairs_terrain.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kleg/core/input/limits.h"

namespace kleg {

StairsTerrain::StairsTerrain(double start, double rise, double run, int steps)
    : start_(start), rise_(rise), run_(run), steps_(steps) {
  if (!(run > kEdgeSmoothingWidth)) throw std::invalid_argument("stairs: run must exceed the edge smoothing width");
  if (steps < 1) throw std::invalid_argument("stairs: at least one step");
}

std::unique_ptr<Terrain> StairsTerrain::fromConfig(const ConfigNode& node) {
  node.allowOnly({"type", "x", "rise", "run", "steps"});
  const double run = node["run"].positive(limits::kCoordinate, "m");
  if (run <= kEdgeSmoothingWidth) {
    std::ostringstream message;
    message << "must be longer than the edge smoothing width (" << kEdgeSmoothingWidth << " m)";
    node["run"].fail(message.str());
  }
  const double rise = node["rise"].magnitude(limits::kCoordinate, "m");
  const int steps = node["steps"].asInteger();
  if (steps < 1) node["steps"].fail("must be at least 1");
  if (std::abs(rise) * steps > limits::kCoordinate) {
    std::ostringstream message;
    message << steps << " steps of " << rise << " m rise beyond the " << limits::kCoordinate << " m a height may have";
    node["steps"].fail(message.str());
  }
  return std::make_unique<StairsTerrain>(node["x"].magnitude(limits::kCoordinate, "m"), rise, run, steps);
}

/// Only the edge nearest to x can be inside its smoothing band, because
/// run > kEdgeSmoothingWidth: with j the nearest edge index (clamped to the
/// flight), every edge before it is fully climbed and every edge after it not
/// yet reached, so h = rise·(j + E(x − start − j·run)) with E the smoothed unit step.
EdgeProfile StairsTerrain::profile(double x) const {
  const double d = x - start_;
  const double nearest = std::clamp(std::round(d / run_), 0.0, static_cast<double>(steps_ - 1));
  EdgeProfile h = rise_ * smoothUnitStep(d - nearest * run_);
  h.value += rise_ * nearest;
  return h;
}

LevelPieces StairsTerrain::levelPieces() const {
  LevelPieces pieces{{}, {0.0}};
  for (int j = 0; j < steps_; ++j) {
    pieces.edges.push_back(start_ + j * run_);
    pieces.heights.push_back(rise_ * (j + 1));
  }
  return pieces;
}

}  // namespace kleg
