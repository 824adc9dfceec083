#pragma once
/// Footholds on good ground: each contact run's nominal foothold along the
/// body path (nominalFoothold) moved to the nearest foothold cell within the
/// leg's reach, and the box of foothold cells grown around it that the NLP
/// may slide the foot in (FootholdRegionConstraint).

#include <Eigen/Core>
#include <vector>

#include "kleg/core/problem/contact_schedule.h"
#include "kleg/core/problem/reference_path.h"
#include "kleg/core/terrain/ground_box.h"
#include "kleg/core/terrain_pass/ground_cells.h"

namespace kleg {

struct Scenario;

struct SnappedFoothold {
  Eigen::Vector3d position;  ///< on the terrain [m]
  GroundBox region;          ///< foothold cells only, holding `position`
  double moved = 0.0;        ///< how far from the nominal place in the ground plane [m]
};

/// One per run of `schedule`, in its order. InputError (key `environment`)
/// when a run has no foothold cell within the leg's reach.
std::vector<SnappedFoothold> snapFootholds(const Scenario& scenario, const ContactSchedule& schedule,
                                           const ReferencePath& path, const GroundCells& cells);

}  // namespace kleg
