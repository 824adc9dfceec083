#include "kleg/core/scenario/reach_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <queue>
#include <vector>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/nlp/counting_sort.h"
#include "kleg/core/scenario/knot_steps.h"
#include "kleg/core/scenario/reach_box.h"

namespace kleg {
namespace {

/// Rounding and solver tolerances never make a plan that just fits refused [m].
constexpr double kSlack = 1e-6;

const char* const kAxisNames[] = {"x", "y", "z"};

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", value);
  return text;
}

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

/// The dotted key of a robot entry when the file writes it, else robot (a
/// robot derived from its URDF).
std::string robotKey(const Scenario& s, const std::string& key, const std::string& written) {
  if (!s.source) return "robot";
  const ConfigNode robot = (*s.source)["robot"];
  return robot.isMap() && robot.has(key) ? written : "robot";
}

/// One stretch of the shortest path from knot 0 to knot N: a foot down from
/// knot `from` to knot `to` (leg ≥ 0), or the momentum between them (leg −1).
struct Stretch {
  int leg = -1;
  int from = 0;
  int to = 0;
  double length = 0.0;  ///< [m]
};

/// The shortest path from knot 0 to knot N in the graph whose nodes are the
/// knots and the runs, with an edge b_λ^a between a run and each knot it
/// holds and the knot steps between neighbouring knots: the most the CoM can
/// move along `axis` over the plan. Infinite when nothing links the ends.
double longestMove(const Scenario& s, const ContactSchedule& schedule, const std::vector<double>& steps, int axis,
                   std::vector<Stretch>* path) {
  const int N = schedule.intervalCount();
  const std::vector<ContactRun>& runs = schedule.runs();
  const int nodes = N + 1 + static_cast<int>(runs.size());
  struct Link {
    int a, b;
    double length;
  };
  std::vector<Link> links;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const double half = s.robot.legs[static_cast<std::size_t>(runs[r].leg)].range[axis];
    for (int i = runs[r].first; i <= runs[r].last; ++i) links.push_back({i, N + 1 + static_cast<int>(r), half});
  }
  for (int i = 0; i < N; ++i)
    if (std::isfinite(steps[static_cast<std::size_t>(i)])) links.push_back({i, i + 1, steps[static_cast<std::size_t>(i)]});
  // Each node's edges, in the order they were linked: the ends of link k
  // are half-edges 2k (at a) and 2k + 1 (at b).
  const auto end = [&](std::size_t h) { return h % 2 == 0 ? links[h / 2].a : links[h / 2].b; };
  const KeyGroups edges = groupByKey(2 * links.size(), nodes, end);
  std::vector<double> distance(static_cast<std::size_t>(nodes), kInfinity);
  std::vector<int> previous(static_cast<std::size_t>(nodes), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[0] = 0.0;
  queue.push({0.0, 0});
  while (!queue.empty()) {
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > distance[static_cast<std::size_t>(node)]) continue;
    if (node == N) break;
    for (int k = edges.starts[static_cast<std::size_t>(node)]; k < edges.starts[static_cast<std::size_t>(node) + 1]; ++k) {
      const auto h = static_cast<std::size_t>(edges.order[static_cast<std::size_t>(k)]);
      const int to = end(h ^ 1);
      const double length = d + links[h / 2].length;
      if (length >= distance[static_cast<std::size_t>(to)]) continue;
      distance[static_cast<std::size_t>(to)] = length;
      previous[static_cast<std::size_t>(to)] = node;
      queue.push({length, to});
    }
  }
  const double longest = distance[static_cast<std::size_t>(N)];
  if (!std::isfinite(longest)) return longest;
  // Back from knot N: a run node between two knots is a foot's stretch.
  std::vector<int> nodes_on_path;
  for (int node = N; node >= 0; node = previous[static_cast<std::size_t>(node)]) nodes_on_path.push_back(node);
  std::reverse(nodes_on_path.begin(), nodes_on_path.end());
  const auto at = [&](int node) { return distance[static_cast<std::size_t>(node)]; };
  for (std::size_t k = 0; k + 1 < nodes_on_path.size();) {
    const int from = nodes_on_path[k];
    if (nodes_on_path[k + 1] > N) {
      const int to = nodes_on_path[k + 2];
      path->push_back({runs[static_cast<std::size_t>(nodes_on_path[k + 1] - N - 1)].leg, from, to, at(to) - at(from)});
      k += 2;
      continue;
    }
    const int to = nodes_on_path[k + 1];
    if (!path->empty() && path->back().leg < 0)
      path->back().to = to, path->back().length += at(to) - at(from);
    else
      path->push_back({-1, from, to, at(to) - at(from)});
    k += 1;
  }
  return longest;
}

std::string stretchText(const Scenario& s, const Stretch& piece) {
  const double dt = s.gait.dt;
  const std::string when = "from t = " + seconds(piece.from * dt) + " to " + seconds(piece.to * dt) + " s";
  if (piece.leg < 0) return "the momentum robot.max_normal_force allows " + when + ", " + metres(piece.length);
  return s.robot.legs[static_cast<std::size_t>(piece.leg)].name + "'s foot, down " + when + ", " + metres(piece.length);
}

/// Along x or y of the heading frame: the goal no farther than the path allows.
ReachVerdict planarVerdict(const Scenario& s, const ContactSchedule& schedule, const Eigen::Matrix3d& Rt, int axis) {
  if (!s.task.final_com_xy) return {};
  const Eigen::Vector3d start = Rt * s.startCom();
  const Eigen::Vector3d goal = Rt * s.goalCom();
  const double needed = std::abs(goal[axis] - start[axis]);
  std::vector<Stretch> path;
  const double longest = longestMove(s, schedule, knotSteps(s, schedule, Rt, axis), axis, &path);
  if (!(needed > longest + kSlack * (1.0 + needed))) return {};
  constexpr std::size_t kListed = 4;
  std::string pieces;
  for (std::size_t k = 0; k < path.size() && k < kListed; ++k) pieces += (k ? "; " : "") + stretchText(s, path[k]);
  if (path.size() > kListed) pieces += "; and " + std::to_string(path.size() - kListed) + " more";
  const std::string along = std::string("along ") + kAxisNames[axis] + (s.task.yaw == 0.0 ? "" : " of the heading");
  return {"task.goal", "the CoM must move " + metres(needed) + " " + along +
                           " from start to goal, but with the written timing the reach boxes let it move at most " +
                           metres(longest) + " (" + pieces + "): lengthen the phases or bring the goal closer"};
}

/// Along z: at every knot some CoM height keeps each foot down on the ground
/// in its box, the start's height among them at knot 0.
ReachVerdict heightVerdict(const Scenario& s, const ContactSchedule& schedule) {
  const double ground = s.environment.terrain->standingHeight(s.task.start.x(), s.task.start.y());
  const double start = s.startCom().z();
  const auto depths = [&](int leg) {  // how far below the CoM its box holds the foot
    const ComSpan span = comSpanFor(s.robot.legs[static_cast<std::size_t>(leg)], 2, ground);
    char text[64];
    std::snprintf(text, sizeof text, "%.3g to %.3g m", span.lower - ground, span.upper - ground);
    return std::string(text);
  };
  for (int i = 0; i < schedule.intervalCount(); ++i) {
    double lower = -kInfinity, upper = kInfinity;
    int high = -1, low = -1;
    for (int leg : schedule.legsInContact(i)) {
      const ComSpan span = comSpanFor(s.robot.legs[static_cast<std::size_t>(leg)], 2, ground);
      if (span.lower > lower) lower = span.lower, high = leg;
      if (span.upper < upper) upper = span.upper, low = leg;
    }
    const auto when = [&] { return "at t = " + seconds(i * s.gait.dt) + " s"; };
    if (lower > upper + kSlack) {
      const std::string& a = s.robot.legs[static_cast<std::size_t>(high)].name;
      const std::string& b = s.robot.legs[static_cast<std::size_t>(low)].name;
      return {robotKey(s, "legs", "robot.legs[" + std::to_string(low) + "].nominal"),
              a + " and " + b + " are both down " + when() + ", but " + a + "'s reach box holds its foot " +
                  depths(high) + " below the CoM and " + b + "'s " + depths(low) +
                  ": no CoM height keeps both on the ground; give the legs nominal heights whose boxes overlap"};
    }
    if (i > 0 || (start >= lower - kSlack && start <= upper + kSlack)) continue;
    const int leg = start < lower ? high : low;
    return {robotKey(s, "nominal_height", "robot.nominal_height"),
            "the CoM starts " + metres(start - ground) + " above the ground, but " +
                s.robot.legs[static_cast<std::size_t>(leg)].name + "'s reach box holds its foot " + depths(leg) +
                " below the CoM: it cannot touch the ground " + when() +
                "; set robot.nominal_height within that, or the leg's nominal and range to reach it"};
  }
  return {};
}

}  // namespace

std::string reachCheckSkipped(const Scenario& s) {
  if (s.planner.enabled) return "the terrain pass sets the heading along its path";
  if (s.task.start_yaw != s.task.yaw) return "the heading turns";
  if (s.model == Model::rigid_body) return "the rigid body's reach box turns with its orientation";
  if (s.gait.optimizesDurations()) return "the phase durations are variables";
  if (s.task.start_time > 0.0 || !s.task.stance_feet.empty() || s.task.start_state.com ||
      s.task.start_state.lin_mom || s.task.start_state.ang_mom || s.task.start_state.orientation)
    return "the plan starts moving";
  if (!s.environment.terrain->isLevel()) return "the ground is not level";
  if (!s.gait.type_plugins.empty()) return "a plugin defines phases";
  return "";
}

ReachVerdict reachVerdict(const Scenario& s) {
  if (!reachCheckSkipped(s).empty()) return {};
  const int N = s.gait.intervalCount();
  const ContactSchedule schedule(phaseSpans(s.gait.phases, s.gait.dt, s.robot.legCount()), s.robot.legCount(), N);
  ReachVerdict verdict = heightVerdict(s, schedule);
  const Eigen::Matrix3d Rt = yawRotation(s.task.yaw).transpose();
  for (int axis = 0; axis < 2 && verdict.key.empty(); ++axis) verdict = planarVerdict(s, schedule, Rt, axis);
  return verdict;
}

void checkReachAtTiming(const Scenario& s) {
  const ReachVerdict verdict = reachVerdict(s);
  if (verdict.key.empty()) return;
  throw InputError(s.where(verdict.key), verdict.key, verdict.message);
}

}  // namespace kleg
