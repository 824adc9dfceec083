#pragma once
/// Which stepping stone each contact run stands on, chosen along the timed
/// body path (docs/model.md, "Stepping stones"). A run's candidates are the
/// stones on which, shrunk by planner.stone_margin, some point lies in the
/// leg's reach box at every knot of the run (at its middle knot alone when
/// no stone has room in all of them: the NLP may still move the body); its
/// foothold there is the point of that room nearest the run's nominal
/// foothold. Per leg the runs in time order form a layered graph, one node per
/// candidate, an edge between the candidates of consecutive runs whose tops
/// differ by at most the leg's vertical reach 2 b^z; the shortest path by
/// Σ (distance to the nominal foothold + the height stepped) over all of the
/// leg's runs is found by dynamic programming over the layers (Dijkstra on a
/// DAG). Legs are chosen apart: the NLP fits one CoM height to the feet down
/// at a knot.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/reference_path.h"

namespace kleg {

struct Scenario;
class StonesTerrain;

struct ChosenStone {
  int stone = -1;                                      ///< index into the terrain's stones
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the foothold on it [m]
  double moved = 0.0;  ///< from the run's nominal foothold in the ground plane [m]
};

/// One per run of `schedule`, in its order. InputError (key
/// environment.terrain) naming the first contact run in time (leg and times)
/// for which no sequence of stones exists, and why.
std::vector<ChosenStone> chooseStones(const Scenario& scenario, const ContactSchedule& schedule,
                                      const ReferencePath& path, const StonesTerrain& terrain);

}  // namespace kleg
