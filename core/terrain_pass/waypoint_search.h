#pragma once
/// The search of the body's waypoints from task.start to task.goal: OMPL's,
/// in the library libkleg_ompl (ompl/), which the first pass that plans a
/// path opens (core/modules/module_library.h). Nothing of OMPL shows here.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "kleg/core/terrain_pass/oriented_box.h"
#include "kleg/core/terrain_pass/traversability.h"

namespace kleg {

struct Scenario;

class WaypointSearch {
 public:
  virtual ~WaypointSearch() = default;
  /// The waypoints from start to goal, simplified and smoothed; none when
  /// the planner finds no path within planner.time_limit.
  virtual std::optional<std::vector<Eigen::Vector2d>> solve() = 0;
};

/// planner.planner (a name in terrainPassPlanners()) over the SE(2) poses of
/// `area` the traversability test accepts; all three outlive the search.
/// Throws ModuleError when libkleg_ompl cannot be opened.
std::unique_ptr<WaypointSearch> makeWaypointSearch(const Scenario& scenario, const OrientedBox& area,
                                                   const Traversability& traversability);

/// The library's file name (its SONAME, as core/CMakeLists.txt builds it)
/// and its entry point, kleg_make_waypoint_search, of this type.
const char* waypointSearchLibrary();
inline constexpr char kWaypointSearchEntry[] = "kleg_make_waypoint_search";
using MakeWaypointSearch = WaypointSearch*(const Scenario&, const OrientedBox&, const Traversability&);

}  // namespace kleg

/// Defined by libkleg_ompl; a program that links its code in (the fuzzers)
/// hands it to provideModuleSymbol.
extern "C" kleg::MakeWaypointSearch kleg_make_waypoint_search;
