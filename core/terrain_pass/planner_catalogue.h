#pragma once
/// The OMPL planners planner.planner may name. Making one is the OMPL
/// module's (ompl/planner_factories.h): naming them needs no OMPL.

#include <string>
#include <vector>

namespace kleg {

/// Iterations after which an optimizing planner (RRTstar, BITstar, …) stops
/// improving its path, so that its result does not depend on the wall clock.
constexpr unsigned kOptimizingIterations = 1000;

/// The names planner.planner accepts, in the order `kleg list` shows them.
std::vector<std::string> terrainPassPlanners();

bool isTerrainPassPlanner(const std::string& name);

}  // namespace kleg
