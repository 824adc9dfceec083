#include "kleg/core/terrain_pass/planner_catalogue.h"

#include <algorithm>
#include <array>

namespace kleg {
namespace {

/// The OMPL geometric planners over SE(2) that finish on their own or by
/// kOptimizingIterations; ompl/planner_factories.cpp makes each.
constexpr std::array<const char*, 22> kPlanners = {
    "RRTConnect", "RRT", "RRTstar", "InformedRRTstar", "RRTsharp", "BiTRRT",
    "TRRT", "LazyRRT", "PRM", "PRMstar", "LazyPRM", "LazyPRMstar",
    "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "BiEST", "SBL",
    "BITstar", "ABITstar", "FMT", "BFMT",
};

}  // namespace

std::vector<std::string> terrainPassPlanners() { return {kPlanners.begin(), kPlanners.end()}; }

bool isTerrainPassPlanner(const std::string& name) {
  return std::any_of(kPlanners.begin(), kPlanners.end(), [&](const char* known) { return name == known; });
}

}  // namespace kleg
