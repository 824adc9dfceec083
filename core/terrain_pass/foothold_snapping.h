#pragma once
/// Footholds on good ground, one per contact run along the timed body path:
/// the foot stands still through the run and the NLP keeps it in the leg's
/// reach box at every knot of it, so the foothold is the run's nominal place
/// (nominalFoothold) moved to the nearest foothold cell in the reach box at
/// the middle of the run when that cell lies in the box of every knot, else
/// to the nearest cell that does; with the box of foothold cells grown around
/// it that the NLP may slide the foot in (FootholdRegionConstraint). A leg
/// passes over a gap while it swings: a run needs ground only at its own knots.
/// With optimized swings the model also holds S_lift in the box at the
/// lift-off knot, so that knot's box joins the run's; and where the feet of
/// a knot cannot share one CoM height (foothold_heights.h: a swing foot 3 cm
/// over a higher tread while another stands on a lower one), a foothold moves
/// to the cell that closes the miss.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain/ground_box.h"
#include "kleg/core/terrain_pass/ground_cells.h"

namespace kleg {

struct Scenario;

struct SnappedFoothold {
  Eigen::Vector3d position;  ///< on the terrain [m]
  GroundBox region;          ///< foothold cells only, holding `position`
  double moved = 0.0;        ///< how far from the nominal place in the ground plane [m]
  /// With optimized durations, a run the written timing leaves without
  /// ground in reach gets the foothold cell nearest its nominal place, and
  /// the optimizer the timing: why it had none, else empty.
  std::string left_to_timing;
};

/// One per run of `schedule`, in its order. InputError (key `environment`,
/// the words of missingFoothold) when a run has no foothold cell within the
/// leg's reach at its middle, unless the gait optimizes its durations: then
/// the run takes the nearest foothold cell (`left_to_timing`).
std::vector<SnappedFoothold> snapFootholds(const Scenario& scenario, const ContactSchedule& schedule,
                                           const ReferencePath& path, const GroundCells& cells);

/// Why the first run without a foothold has none, nothing when every run has
/// one: the leg, when its reach lies wholly over refused ground (and the gap's
/// edges along the walk), and how long the leg would have to be in the air to
/// pass over it (a swing then, a longer one, or a flight phase); or that its
/// contact lasts longer than its reach can stand beside the gap.
std::optional<std::string> missingFoothold(const Scenario& scenario, const ContactSchedule& schedule,
                                           const ReferencePath& path, const GroundCells& cells);

}  // namespace kleg
