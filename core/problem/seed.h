#pragma once
/// What the terrain pass (or, without one, the straight line) hands the
/// assembler: the reference path, the footholds it chose, and any extra
/// constraint blocks the environment asks for (safe foothold regions, a
/// corridor around the path). On flat ground without regions there are none,
/// so the problem is exactly SPEC section 1's.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "kleg/core/problem/reference_path.h"

namespace kleg {

class ProblemBuilder;
struct Scenario;

struct Seed {
  std::shared_ptr<const ReferencePath> path;
  /// Snapped footholds by (leg, first interval of the run); a run missing here
  /// gets the nominal foothold of SPEC section 1.
  std::map<std::pair<int, int>, Eigen::Vector3d> footholds;
  /// Extra blocks, added after the phases.
  std::vector<std::function<void(ProblemBuilder&)>> extensions;
};

/// The seed without a terrain pass: the minimum-jerk straight line.
Seed straightLineSeed(const Scenario& scenario);

}  // namespace kleg
