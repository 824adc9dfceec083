#include "kleg/core/terrain_pass/stone_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kleg/core/input/error.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/stones_terrain.h"
#include "kleg/core/terrain_pass/knot_reach.h"
#include "kleg/core/terrain_pass/pass_text.h"

namespace kleg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A stone a run may stand on, and where.
struct Candidate {
  int stone = -1;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double distance = 0.0;  ///< to the nominal foothold [m]
};

class StoneChooser {
 public:
  StoneChooser(const Scenario& scenario, const ContactSchedule& schedule, const ReferencePath& path,
               const StonesTerrain& terrain)
      : reach_(scenario, schedule, path), terrain_(terrain) {}

  std::vector<ChosenStone> choose() const;

 private:
  std::vector<Candidate> candidates(const ContactRun& run) const;
  std::string runText(const ContactRun& run) const {
    const double dt = reach_.dt();
    return "no stone for leg " + reach_.legOf(run).name + ", on the ground from t = " + shortNumber(run.first * dt) +
           " to " + shortNumber((run.last + 1) * dt) + " s";
  }
  std::string noCandidate(const ContactRun& run) const;
  [[noreturn]] void refuse(const std::string& message) const {
    throw InputError(reach_.scenario().where("environment.terrain"), "environment.terrain", message);
  }

  RunReach reach_;
  const StonesTerrain& terrain_;
};

std::vector<Candidate> StoneChooser::candidates(const ContactRun& run) const {
  const double margin = reach_.scenario().planner.stone_margin, dt = reach_.dt();
  const Eigen::Vector2d goal = reach_.nominal(run);
  const std::vector<KnotReach> boxes = reach_.boxesOf(run);
  const KnotReach& middle = boxes[static_cast<std::size_t>(
      std::clamp(static_cast<int>(std::floor(run.middleTime(dt) / dt)) - run.first, 0,
                 static_cast<int>(boxes.size()) - 1))];
  std::vector<HalfPlane> every;
  for (const KnotReach& box : boxes) {
    const std::vector<HalfPlane> sides = box.sides();
    every.insert(every.end(), sides.begin(), sides.end());
  }

  const auto room = [&](const std::vector<HalfPlane>& sides, const Eigen::AlignedBox2d& near) {
    std::vector<Candidate> found;
    for (int k : terrain_.stonesNear(near)) {
      const Polygon left = clip(terrain_.stones()[static_cast<std::size_t>(k)].insetPolygon(margin), sides);
      if (left.empty()) continue;
      const Eigen::Vector2d p = nearestPoint(left, goal);
      found.push_back({k, p, (p - goal).norm()});
    }
    return found;
  };
  std::vector<Candidate> found = room(every, middle.bounds());
  if (found.empty()) found = room(middle.sides(), middle.bounds());
  return found;
}

std::string StoneChooser::noCandidate(const ContactRun& run) const {
  const Eigen::Vector2d goal = reach_.nominal(run);
  const auto [nearest, distance] = terrain_.nearestStone(goal);
  return runText(run) + ": no stone leaves room for a foothold planner.stone_margin " +
         shortNumber(reach_.scenario().planner.stone_margin) + " m inside its edge within the leg's reach box at the middle "
         "of the run; the nearest, stone " + std::to_string(nearest) + ", lies " + shortNumber(distance) +
         " m from its nominal foothold " + groundPoint(goal) + ", and the box reaches " +
         shortNumber(reach_.legOf(run).range.x()) + " m by " + shortNumber(reach_.legOf(run).range.y()) + " m either side of it";
}

std::vector<ChosenStone> StoneChooser::choose() const {
  const ContactSchedule& schedule = reach_.schedule();
  const std::vector<ContactRun>& runs = schedule.runs();
  std::vector<ChosenStone> chosen(runs.size());
  // Failures of each leg, kept to name the one earliest in time.
  const ContactRun* first_failure = nullptr;
  std::string failure;
  const auto fail = [&](const ContactRun& run, std::string why) {
    if (first_failure == nullptr || run.first < first_failure->first) first_failure = &run, failure = std::move(why);
  };

  for (int leg = 0; leg < schedule.legCount(); ++leg) {
    std::vector<int> order;  // the leg's runs, in time
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (runs[r].leg == leg) order.push_back(static_cast<int>(r));
    if (order.empty()) continue;
    const double reach = 2.0 * reach_.scenario().robot.legs[static_cast<std::size_t>(leg)].range.z();
    std::vector<std::vector<Candidate>> layers;
    std::vector<std::vector<double>> cost;
    std::vector<std::vector<int>> from;
    bool failed = false;
    for (std::size_t j = 0; j < order.size() && !failed; ++j) {
      const ContactRun& run = runs[static_cast<std::size_t>(order[j])];
      layers.push_back(candidates(run));
      const std::vector<Candidate>& layer = layers.back();
      if (layer.empty()) {
        fail(run, noCandidate(run));
        failed = true;
        break;
      }
      cost.emplace_back(layer.size(), kInf);
      from.emplace_back(layer.size(), -1);
      for (std::size_t c = 0; c < layer.size(); ++c) {
        const double top = terrain_.stones()[static_cast<std::size_t>(layer[c].stone)].height;
        if (j == 0) {
          cost[j][c] = layer[c].distance;
          continue;
        }
        const std::vector<Candidate>& before = layers[j - 1];
        for (std::size_t b = 0; b < before.size(); ++b) {
          const double step = std::abs(top - terrain_.stones()[static_cast<std::size_t>(before[b].stone)].height);
          if (step > reach || !(cost[j - 1][b] < kInf)) continue;
          const double total = cost[j - 1][b] + step + layer[c].distance;
          if (total < cost[j][c]) cost[j][c] = total, from[j][c] = static_cast<int>(b);
        }
      }
      if (std::none_of(cost[j].begin(), cost[j].end(), [](double v) { return v < kInf; })) {
        fail(run, runText(run) + ": every stone in its reach differs in height by more than the leg's vertical "
                                 "reach 2·range_z = " + shortNumber(reach) +
                                 " m from every stone the run before can stand on");
        failed = true;
      }
    }
    if (failed) continue;
    // Back along the cheapest path.
    const std::vector<double>& last = cost.back();
    int c = static_cast<int>(std::min_element(last.begin(), last.end()) - last.begin());
    for (std::size_t j = order.size(); j-- > 0;) {
      const Candidate& pick = layers[j][static_cast<std::size_t>(c)];
      const ContactRun& run = runs[static_cast<std::size_t>(order[j])];
      ChosenStone& out = chosen[static_cast<std::size_t>(order[j])];
      out.stone = pick.stone;
      out.position = Eigen::Vector3d(pick.point.x(), pick.point.y(), terrain_.height(pick.point.x(), pick.point.y()));
      out.moved = (pick.point - reach_.nominal(run)).norm();
      c = from[j][static_cast<std::size_t>(c)];
    }
  }
  if (first_failure != nullptr) refuse(failure);
  return chosen;
}

}  // namespace

std::vector<ChosenStone> chooseStones(const Scenario& scenario, const ContactSchedule& schedule,
                                      const ReferencePath& path, const StonesTerrain& terrain) {
  return StoneChooser(scenario, schedule, path, terrain).choose();
}

}  // namespace kleg
