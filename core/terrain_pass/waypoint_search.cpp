#include "kleg/core/terrain_pass/waypoint_search.h"

#include "kleg/core/modules/module_library.h"

namespace kleg {

const char* waypointSearchLibrary() { return KLEG_OMPL_LIBRARY; }

std::unique_ptr<WaypointSearch> makeWaypointSearch(const Scenario& scenario, const OrientedBox& area,
                                                   const Traversability& traversability) {
  static MakeWaypointSearch* const make =
      moduleFunction<MakeWaypointSearch>(waypointSearchLibrary(), kWaypointSearchEntry);
  return std::unique_ptr<WaypointSearch>(make(scenario, area, traversability));
}

}  // namespace kleg
