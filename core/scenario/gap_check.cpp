#include "kleg/core/scenario/gap_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "kleg/core/input/error.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/scenario/knot_steps.h"

namespace kleg {
namespace {

/// Positions within this of a band's edge are out of it [m].
constexpr double kSlack = 1e-9;
/// The spacing at which the walk is searched for refused ground [m].
constexpr double kScanStep = 0.005;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::abs(value) < 1e-12 ? 0.0 : value);
  return text;
}

/// The stretches of x, [G0, G1], over which the terrain refuses every
/// foothold along the line y = `y`, between `from` and `to`.
std::vector<std::pair<double, double>> refusedStretches(const Terrain& terrain, double y, double from, double to) {
  const auto refused = [&](double x) { return !terrain.footholdAllowed(x, y); };
  const auto edge = [&](double allowed, double not_allowed) {  // bisected to the refused side
    for (int k = 0; k < 40; ++k) {
      const double middle = 0.5 * (allowed + not_allowed);
      (refused(middle) ? not_allowed : allowed) = middle;
    }
    return not_allowed;
  };
  std::vector<std::pair<double, double>> stretches;
  const int steps = static_cast<int>(std::ceil((to - from) / kScanStep));
  double near = 0.0;
  bool inside = false;
  for (int k = 0; k <= steps; ++k) {
    const double x = from + (to - from) * k / steps;
    if (refused(x) == inside) continue;
    const double previous = from + (to - from) * (k - 1) / steps;
    if (!inside) near = k == 0 ? x : edge(previous, x);
    else stretches.emplace_back(near, edge(x, previous));
    inside = !inside;
  }
  if (inside) stretches.emplace_back(near, to);
  return stretches;
}

/// A leg's band of CoM x that a foot down keeps the CoM out of, (lower, upper).
struct Band {
  double lower = 0.0, upper = 0.0;
  bool empty() const { return !(upper > lower); }
};

using Intervals = std::vector<std::pair<double, double>>;

/// The CoM x the knots can reach from the start, band by band: whether the
/// goal is among them at the last knot.
bool crosses(const Scenario& s, const ContactSchedule& schedule, const std::vector<Band>& bands,
             const std::vector<int>& legs, const std::vector<double>& steps) {
  const int N = schedule.intervalCount();
  const auto outside = [&](Intervals set, int knot) {
    if (knot >= N) return set;
    for (const int leg : legs) {
      const Band& band = bands[static_cast<std::size_t>(leg)];
      if (band.empty() || !schedule.inContact(knot, leg)) continue;
      Intervals kept;
      for (const auto& [a, b] : set) {
        if (a < band.lower + kSlack) kept.emplace_back(a, std::min(b, band.lower + kSlack));
        if (b > band.upper - kSlack) kept.emplace_back(std::max(a, band.upper - kSlack), b);
      }
      set = std::move(kept);
    }
    return set;
  };
  // An end whose feet stand over the gap is the terrain pass's to refuse.
  const double start = s.startCom().x(), goal = s.goalCom().x();
  if (outside({{start, start}}, 0).empty() || (s.task.final_com_xy && outside({{goal, goal}}, N - 1).empty()))
    return true;
  Intervals reach = outside({{start, start}}, 0);
  for (int i = 0; i < N && !reach.empty(); ++i) {
    Intervals grown;
    for (const auto& [a, b] : reach) {
      const double step = steps[static_cast<std::size_t>(i)];
      if (!grown.empty() && a - step <= grown.back().second) grown.back().second = std::max(grown.back().second, b + step);
      else grown.emplace_back(a - step, b + step);
    }
    reach = outside(std::move(grown), i + 1);
  }
  if (!s.task.final_com_xy) return !reach.empty();
  return std::any_of(reach.begin(), reach.end(),
                     [&](const auto& r) { return goal >= r.first - kSlack && goal <= r.second + kSlack; });
}

}  // namespace

std::string gapCheckSkipped(const Scenario& s) {
  if (!s.planner.enabled) return "the terrain pass is off";
  if (s.environment.terrain->type() != "gap") return "the terrain is not a gap";
  if (!s.environment.no_go.empty()) return "no-go regions may bend the walk";
  if (s.task.start_yaw != s.task.yaw) return "the heading turns";
  if (s.gait.optimizesDurations()) return "the phase durations are variables";
  if (s.task.start_time > 0.0 || !s.task.stance_feet.empty() || s.task.start_state.com ||
      s.task.start_state.lin_mom || s.task.start_state.ang_mom || s.task.start_state.orientation)
    return "the plan starts moving";
  if (!s.gait.type_plugins.empty()) return "a plugin defines phases";
  return "";
}

std::optional<GapVerdict> gapVerdict(const Scenario& s, const ContactSchedule& schedule, double speed_limit) {
  if (!gapCheckSkipped(s).empty()) return std::nullopt;
  const int N = schedule.intervalCount();
  const double dt = s.gait.dt, T = N * dt, psi = s.task.yaw;
  const double a_max = s.environment.friction * s.environment.gravity;
  const double walk = (s.task.goal - s.task.start).norm();
  const double v_timing = std::min(0.5 * a_max * T, std::sqrt(a_max * walk));
  const double v_max = std::min(v_timing, speed_limit);
  std::vector<double> steps = knotSteps(s, schedule, Eigen::Matrix3d::Identity(), 0);
  double fastest = 0.0;  // the largest step, over Δt [m/s]
  for (double& step : steps) step = std::min(step, v_max * dt), fastest = std::max(fastest, step / dt);

  const Eigen::Matrix3d R = yawRotation(psi);
  double farthest = 0.0;
  for (const Leg& leg : s.robot.legs) farthest = std::max(farthest, leg.nominal.head<2>().norm() + leg.range.head<2>().norm());
  const double from = std::min(s.task.start.x(), s.task.goal.x()) - farthest;
  const double to = std::max(s.task.start.x(), s.task.goal.x()) + farthest;
  for (const auto& [near, far] : refusedStretches(*s.environment.terrain, s.task.start.y(), from, to)) {
    std::vector<Band> bands;
    std::vector<int> all;
    for (std::size_t l = 0; l < s.robot.legs.size(); ++l) {
      const Leg& leg = s.robot.legs[l];
      const double h = leg.range.x() * std::abs(std::cos(psi)) + leg.range.y() * std::abs(std::sin(psi));
      const double r = (R * leg.nominal).x();
      bands.push_back({near - r + h, far - r - h});
      all.push_back(static_cast<int>(l));
    }
    if (crosses(s, schedule, bands, all, steps)) continue;

    // The legs of one band that alone refuse it (legs side by side share one).
    GapVerdict verdict;
    verdict.near_edge = near, verdict.far_edge = far;
    for (std::size_t l = 0; l < bands.size() && verdict.legs.empty(); ++l) {
      std::vector<int> group;
      for (std::size_t j = 0; j < bands.size(); ++j)
        if (std::abs(bands[j].lower - bands[l].lower) < 1e-9 && std::abs(bands[j].upper - bands[l].upper) < 1e-9)
          group.push_back(static_cast<int>(j));
      if (!bands[l].empty() && !crosses(s, schedule, bands, group, steps)) verdict.legs = group;
    }
    if (verdict.legs.empty()) verdict.legs = all;
    const Band& band = bands[static_cast<std::size_t>(verdict.legs.front())];
    verdict.reach = (far - near) - (band.upper - band.lower);
    // The longest stretch of knots at which none of the legs is down.
    int longest = 0;
    for (int i = 0, free = 0; i < N; ++i) {
      const bool down = std::any_of(verdict.legs.begin(), verdict.legs.end(),
                                    [&](int leg) { return schedule.inContact(i, leg); });
      free = down ? 0 : free + 1;
      longest = std::max(longest, free);
    }
    verdict.air = (longest + 1) * dt;
    verdict.speed = fastest;
    verdict.crossable = verdict.reach + fastest * verdict.air;

    std::string names;
    for (std::size_t k = 0; k < verdict.legs.size(); ++k)
      names += (k == 0 ? "" : k + 1 == verdict.legs.size() ? " and " : ", ") +
               s.robot.legs[static_cast<std::size_t>(verdict.legs[k])].name;
    const bool several = verdict.legs.size() > 1;
    const double width = far - near;
    const double air_needed = (width - verdict.reach) / fastest;
    const double flight = std::ceil(air_needed / dt - 1.0 - 1e-9) * dt;
    const double range = 0.5 * (width - fastest * verdict.air) / (std::abs(std::cos(psi)) + 1e-300);
    const std::string speed_why = fastest < v_max - 1e-9         ? "the momentum robot.max_normal_force allows"
                                  : v_max < v_timing - 1e-9        ? "the fastest the terrain pass times the body, 3 L/T"
                                  : v_max < std::sqrt(a_max * walk) ? "μ g0 T/2"
                                                                    : "√(μ g0 D) over the walk D = " + number(walk) + " m";
    verdict.message =
        "the gait cannot carry " + names + " over the gap from x = " + number(near) + " to " + number(far) + " m, " +
        number(width) + " m wide: a reach row of interval i holds at c_i only, so the CoM passes " +
        (several ? "their" : "its") + " band only between knots at which " + (several ? "none of them" : "it") +
        " is down, at most " + number(verdict.air) + " s apart" + (longest == 0 ? " (one interval)" : "") +
        ", and crosses at most 2 b_x + v_max·" + number(verdict.air) + " s = " + number(verdict.reach) + " + " +
        number(fastest * verdict.air) + " = " + number(verdict.crossable) + " m, v_max = " + number(fastest) +
        " m/s (" + speed_why + ", μ " + number(s.environment.friction) + "); the smallest change that crosses it: " +
        names + " in the air together for " + number(flight + dt) + " s (a flight phase of " + number(flight) +
        " s between their contacts), or a reach range x of " + number(range) + " m";
    return verdict;
  }
  return std::nullopt;
}

void checkGapCrossing(const Scenario& s) {
  const int N = s.gait.intervalCount();
  const ContactSchedule schedule(phaseSpans(s.gait.phases, s.gait.dt, s.robot.legCount()), s.robot.legCount(), N);
  if (const std::optional<GapVerdict> verdict = gapVerdict(s, schedule))
    throw InputError(s.where("environment.terrain"), "environment.terrain", verdict->message);
}

}  // namespace kleg
