#pragma once
/// The first guess of an optimized swing's positions P_λ,j when nothing
/// better is known: on the straight line from the lift-off foothold to the
/// touch-down foothold, raised by the clearance above the higher of that line
/// and the terrain. One function, so that a guess the terrain pass makes can
/// take its place.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/model/air_run.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

/// P_j for j = a..b+1 of `run` [m]. A run with a free end passes the same
/// foothold as `lift` and `touch`.
std::vector<Eigen::Vector3d> straightSwingGuess(const AirRun& run, const Eigen::Vector3d& lift,
                                                const Eigen::Vector3d& touch, double clearance,
                                                const Terrain& terrain);

}  // namespace kleg
