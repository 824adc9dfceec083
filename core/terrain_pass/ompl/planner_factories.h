#pragma once
/// Making the planner planner.planner names, over OMPL's SE(2) space.

#include <memory>
#include <string>

#include <ompl/base/Planner.h>

namespace kleg {

/// The planner called `name` over `space`; nullptr for a name not in
/// terrainPassPlanners().
ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& space);

}  // namespace kleg
