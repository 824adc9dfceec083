#include "kleg/core/terrain_pass/stone_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kleg/core/input/error.h"
#include "kleg/core/model/nominal_foothold.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/stones_terrain.h"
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

/// The leg's reach box at a knot as four half-planes, and its world-axis box.
struct KnotBox {
  std::vector<HalfPlane> sides;
  Eigen::AlignedBox2d bounds;
};

class StoneChooser {
 public:
  StoneChooser(const Scenario& scenario, const ContactSchedule& schedule, const ReferencePath& path,
               const StonesTerrain& terrain)
      : scenario_(scenario), schedule_(schedule), path_(path), terrain_(terrain), dt_(scenario.gait.dt) {}

  std::vector<ChosenStone> choose() const;

 private:
  KnotBox boxAt(int leg, int knot) const;
  /// The knots whose reach box holds the run's foothold (foothold_snapping.h's
  /// rule: first … last, and the lift-off knot with optimized swings).
  std::vector<int> knotsOf(const ContactRun& run) const;
  std::vector<Candidate> candidates(const ContactRun& run) const;
  Eigen::Vector2d target(const ContactRun& run) const {
    return nominalFoothold(path_, run, dt_, legOf(run).nominal).head<2>();
  }
  const Leg& legOf(const ContactRun& run) const { return scenario_.robot.legs[static_cast<std::size_t>(run.leg)]; }
  std::string runText(const ContactRun& run) const {
    return "no stone for leg " + legOf(run).name + ", on the ground from t = " + shortNumber(run.first * dt_) +
           " to " + shortNumber((run.last + 1) * dt_) + " s";
  }
  std::string noCandidate(const ContactRun& run) const;
  [[noreturn]] void refuse(const std::string& message) const {
    throw InputError(scenario_.where("environment.terrain"), "environment.terrain", message);
  }

  const Scenario& scenario_;
  const ContactSchedule& schedule_;
  const ReferencePath& path_;
  const StonesTerrain& terrain_;
  double dt_;
};

KnotBox StoneChooser::boxAt(int leg, int knot) const {
  const Leg& l = scenario_.robot.legs[static_cast<std::size_t>(leg)];
  const double t = knot * dt_;
  const Eigen::Matrix2d R = yawRotation(path_.yaw(t)).topLeftCorner<2, 2>();
  const Eigen::Vector2d center = path_.position(t).head<2>() + R * l.nominal.head<2>();
  KnotBox box;
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector2d u = R.col(a);
    const double half = l.range[a];
    box.sides.push_back({u, u.dot(center) - half});      // u·p ≥ u·c − b
    box.sides.push_back({-u, -u.dot(center) - half});    // u·p ≤ u·c + b
  }
  const Eigen::Vector2d extent = R.cwiseAbs() * l.range.head<2>();
  box.bounds = Eigen::AlignedBox2d(center - extent, center + extent);
  return box;
}

std::vector<int> StoneChooser::knotsOf(const ContactRun& run) const {
  const bool lift_off = scenario_.robot.optimizesSwings() && run.last + 1 < schedule_.intervalCount();
  std::vector<int> knots;
  for (int i = run.first; i <= run.last + (lift_off ? 1 : 0); ++i) knots.push_back(i);
  return knots;
}

std::vector<Candidate> StoneChooser::candidates(const ContactRun& run) const {
  const double margin = scenario_.planner.stone_margin;
  const Eigen::Vector2d goal = target(run);
  std::vector<KnotBox> boxes;
  for (int knot : knotsOf(run)) boxes.push_back(boxAt(run.leg, knot));
  const KnotBox& middle = boxes[static_cast<std::size_t>(
      std::clamp(static_cast<int>(std::floor(run.middleTime(dt_) / dt_)) - run.first, 0,
                 static_cast<int>(boxes.size()) - 1))];
  std::vector<HalfPlane> every;
  for (const KnotBox& box : boxes) every.insert(every.end(), box.sides.begin(), box.sides.end());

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
  std::vector<Candidate> found = room(every, middle.bounds);
  if (found.empty()) found = room(middle.sides, middle.bounds);
  return found;
}

std::string StoneChooser::noCandidate(const ContactRun& run) const {
  const Eigen::Vector2d goal = target(run);
  const auto [nearest, distance] = terrain_.nearestStone(goal);
  return runText(run) + ": no stone leaves room for a foothold planner.stone_margin " +
         shortNumber(scenario_.planner.stone_margin) + " m inside its edge within the leg's reach box at the middle "
         "of the run; the nearest, stone " + std::to_string(nearest) + ", lies " + shortNumber(distance) +
         " m from its nominal foothold " + groundPoint(goal) + ", and the box reaches " +
         shortNumber(legOf(run).range.x()) + " m by " + shortNumber(legOf(run).range.y()) + " m either side of it";
}

std::vector<ChosenStone> StoneChooser::choose() const {
  const std::vector<ContactRun>& runs = schedule_.runs();
  std::vector<ChosenStone> chosen(runs.size());
  // Failures of each leg, kept to name the one earliest in time.
  const ContactRun* first_failure = nullptr;
  std::string failure;
  const auto fail = [&](const ContactRun& run, std::string why) {
    if (first_failure == nullptr || run.first < first_failure->first) first_failure = &run, failure = std::move(why);
  };

  for (int leg = 0; leg < schedule_.legCount(); ++leg) {
    std::vector<int> order;  // the leg's runs, in time
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (runs[r].leg == leg) order.push_back(static_cast<int>(r));
    if (order.empty()) continue;
    const double reach = 2.0 * scenario_.robot.legs[static_cast<std::size_t>(leg)].range.z();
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
      out.moved = (pick.point - target(run)).norm();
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
