#pragma once
/// What the terrain pass (or, without one, the straight line) hands the
/// assembler, as data: the reference path, the footholds it chose, the box of
/// good ground each foothold keeps to and the disc around the path the CoM
/// keeps to. The assembler turns the boxes into a FootholdRegionConstraint,
/// the stones into a StoneRegionConstraint and the discs into a
/// ComCorridorConstraint. On flat ground without regions
/// there are neither, so the problem is exactly the one of docs/model.md.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain/ground_box.h"
#include "kleg/core/terrain/stone.h"

namespace kleg {

/// The disc ‖c_i^{xy} − center‖ ≤ radius the CoM keeps to at one knot.
struct CorridorDisc {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< p_i [m]
  double radius = 0.0;                               ///< ρ_i > 0 [m]
};

/// Where the terrain pass's body path came from.
enum class BodyPathSource {
  planner,            ///< the planner, with ground for every leg at every pose
  planner_legs_down,  ///< the planner, with ground for the legs the gait has down
  straight_line,      ///< the straight line, with ground for the legs down: no search
  in_place,           ///< start and goal coincide: nothing to search
};

/// What the terrain pass did, for the one line kleg prints of it.
struct TerrainPassSummary {
  std::string planner;        ///< planner.planner
  BodyPathSource source = BodyPathSource::planner;
  double path_length = 0.0;   ///< of the body path in the ground plane [m]
  double seconds = 0.0;       ///< wall time of the whole pass [s]
  int footholds = 0;          ///< contact runs given a foothold
  int moved = 0;              ///< footholds snapping moved off their nominal place
  double largest_move = 0.0;  ///< the farthest of those moves [m]
  bool on_stones = false;     ///< the footholds are the stone search's (a stones terrain), not snapped to cells
  /// Contact runs the written timing leaves without ground in reach, whose
  /// timing the optimized durations must find, and why the first has none.
  int left_to_timing = 0;
  std::string first_left_to_timing;
  /// The body's timing along the path is the one the pass searched for, not
  /// the minimum-jerk one, and the fastest it moves [m/s].
  bool retimed = false;
  double fastest = 0.0;
};

struct Seed {
  std::shared_ptr<const ReferencePath> path;
  /// Per contact run, in the order of ContactSchedule::runs(): the snapped
  /// foothold. A run without one (or an empty list) gets the nominal
  /// foothold (docs/model.md).
  std::vector<std::optional<Eigen::Vector3d>> footholds;
  /// Per contact run: the box its foothold stays in, where one applies.
  std::vector<std::optional<GroundBox>> foothold_regions;
  /// Per contact run, on a stones terrain: the stone its foothold keeps
  /// planner.stone_margin inside of (StoneRegionConstraint).
  std::vector<std::optional<Stone>> stones;
  /// Per knot: the disc the CoM stays in, where one applies.
  std::vector<std::optional<CorridorDisc>> corridor;
  /// What the terrain pass did; nothing without one.
  std::optional<TerrainPassSummary> terrain_pass;
};

}  // namespace kleg
