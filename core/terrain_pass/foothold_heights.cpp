#include "kleg/core/terrain_pass/foothold_heights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kleg/core/model/air_run.h"
#include "kleg/core/scenario/reach_box.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/swing_terrain.h"
#include "kleg/core/terrain_pass/swing_guess.h"

namespace kleg {

FootHeights::FootHeights(const Scenario& scenario, const ContactSchedule& schedule) : scenario_(scenario) {
  const int N = schedule.intervalCount();
  asks_.resize(static_cast<std::size_t>(N + 1));
  for (int j = 0; j <= N; ++j)
    for (int leg = 0; leg < schedule.legCount(); ++leg) {
      const Leg& l = scenario.robot.legs[static_cast<std::size_t>(leg)];
      Ask ask;
      ask.offset = -l.nominal.z(), ask.half = l.range.z();
      const int here = j < N ? schedule.runAt(j, leg) : -1;
      if (here >= 0) {
        ask.kind = Ask::Kind::ground, ask.run = here;
      } else if (j > 0 && j < N && schedule.runAt(j - 1, leg) >= 0) {
        ask.kind = Ask::Kind::ground, ask.run = schedule.runAt(j - 1, leg);  // the lift-off knot
      } else if (j < N) {
        // In the air on interval j (the last knot holds no stance box, and a free end asks only h̄).
        int a = j, touch_at = j;
        while (a > 0 && schedule.runAt(a - 1, leg) < 0) --a;
        while (touch_at < N && schedule.runAt(touch_at, leg) < 0) ++touch_at;
        const int k = j - a, n = touch_at - a;
        if (a > 0 && touch_at < N && inClearanceWindow(k, n)) {
          ask.kind = Ask::Kind::swing, ask.offset += scenario.robot.swing_clearance;
          ask.run = schedule.runAt(a - 1, leg), ask.touch = schedule.runAt(touch_at, leg), ask.intervals = n;
          ask.near = k == n - 1 ? Ask::Near::touch : k == 1 ? Ask::Near::lift : Ask::Near::lower;
          if (scenario.derived_robot)
            ask.foot_radius = scenario.derived_robot->legs[static_cast<std::size_t>(leg)].foot_radius;
        }
      }
      asks_[static_cast<std::size_t>(j)].push_back(ask);
    }
}

/// Sampled on rings, which meet a straight edge within 2 % of the radius.
double FootHeights::groundNear(const Eigen::Vector2d& p, double radius) const {
  constexpr int kRings = 3, kDirections = 16;
  constexpr double kTurn = 6.283185307179586 / kDirections;
  const Terrain& terrain = *scenario_.environment.terrain;
  double highest = terrain.height(p.x(), p.y());
  for (int ring = 1; ring <= kRings; ++ring)
    for (int d = 0; d < kDirections; ++d) {
      const Eigen::Vector2d q = p + radius * ring / kRings * Eigen::Vector2d(std::cos(d * kTurn), std::sin(d * kTurn));
      highest = std::max(highest, terrain.height(q.x(), q.y()));
    }
  return highest;
}

double FootHeights::miss(int knot, const std::vector<Eigen::Vector3d>& feet, int* high, int* low) const {
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  const std::vector<Ask>& asks = asks_[static_cast<std::size_t>(knot)];
  for (std::size_t leg = 0; leg < asks.size(); ++leg) {
    const Ask& ask = asks[leg];
    if (ask.kind == Ask::Kind::none) continue;
    const Eigen::Vector3d& lift = feet[static_cast<std::size_t>(ask.run)];
    if (ask.kind == Ask::Kind::ground) {
      const ComSpan span = comSpanFor(scenario_.robot.legs[leg], 2, lift.z());
      if (span.lower > lower) lower = span.lower, *high = ask.run;
      if (span.upper < upper) upper = span.upper, *low = ask.run;
      continue;
    }
    // h̄'s disc as the swing guess builds it, widened as h̄'s nodes widen it (3√2 δ).
    const Eigen::Vector3d& touch = feet[static_cast<std::size_t>(ask.touch)];
    const double step = (touch - lift).head<2>().norm() * largestGuessShare(ask.intervals);
    const double radius = swingDiscRadius(ask.foot_radius, step) + 3.0 * std::sqrt(2.0) * kSwingTerrainSpacing;
    const double infinity = std::numeric_limits<double>::infinity();
    const double at_lift = ask.near == Ask::Near::touch ? infinity : groundNear(lift.head<2>(), radius);
    const double at_touch = ask.near == Ask::Near::lift ? infinity : groundNear(touch.head<2>(), radius);
    const double g = std::min(at_lift, at_touch);
    if (g + ask.offset - ask.half > lower) lower = g + ask.offset - ask.half, *high = at_lift <= at_touch ? ask.run : ask.touch;
  }
  return std::max(0.0, lower - upper);
}

double FootHeights::totalMiss(const std::vector<Eigen::Vector3d>& feet) const {
  double sum = 0.0;
  int high = -1, low = -1;
  for (int j = 0; j < knotCount(); ++j) sum += miss(j, feet, &high, &low);
  return sum;
}

}  // namespace kleg
