#pragma once
/// The OMPL planners planner.planner may name, and making one by name. OMPL
/// is only forward-declared here: its headers stay in the .cpp files of the
/// terrain pass.

#include <memory>
#include <string>
#include <vector>

namespace ompl::base {
class Planner;
class SpaceInformation;
}  // namespace ompl::base

namespace kleg {

/// Iterations after which an optimizing planner (RRTstar, BITstar, …) stops
/// improving its path, so that its result does not depend on the wall clock.
constexpr unsigned kOptimizingIterations = 1000;

/// The names planner.planner accepts, in the order `kleg list` shows them.
std::vector<std::string> terrainPassPlanners();

bool isTerrainPassPlanner(const std::string& name);

/// The planner called `name` over `space`; nullptr for a name not in
/// terrainPassPlanners().
std::shared_ptr<ompl::base::Planner> makePlanner(const std::string& name,
                                                 const std::shared_ptr<ompl::base::SpaceInformation>& space);

}  // namespace kleg
