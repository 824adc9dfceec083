#include "kleg/core/terrain_pass/timing_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "kleg/core/model/rotation.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {
namespace {

/// Whether each leg's reach box holds a foothold cell at a progress along
/// the path, asked once per leg and grid step.
class GroundInReach {
 public:
  GroundInReach(const Scenario& scenario, const TimedPath& path, const GroundCells& cells)
      : scenario_(scenario), path_(path), cells_(cells) {}

  bool at(int leg, double sigma) const {
    const Leg& l = scenario_.robot.legs[static_cast<std::size_t>(leg)];
    const double psi = path_.yawAt(sigma);
    const Eigen::Vector2d hip =
        path_.pointAt(sigma).head<2>() + yawRotation(psi).topLeftCorner<2, 2>() * l.nominal.head<2>();
    return cells_.nearestFoothold(hip, hip, psi, l.range.head<2>()).has_value();
  }

 private:
  const Scenario& scenario_;
  const TimedPath& path_;
  const GroundCells& cells_;
};

/// The legs whose box must hold ground at each knot 0 … N: a run's knots
/// first … last, and with optimized swings the lift-off knot after it.
std::vector<std::vector<int>> legsAtKnots(const Scenario& scenario, const ContactSchedule& schedule) {
  const int N = schedule.intervalCount();
  std::vector<std::vector<int>> legs(static_cast<std::size_t>(N + 1));
  for (const ContactRun& run : schedule.runs()) {
    const bool lift_off = scenario.robot.optimizesSwings() && run.last + 1 < N;
    for (int i = run.first; i <= run.last + (lift_off ? 1 : 0); ++i) legs[static_cast<std::size_t>(i)].push_back(run.leg);
  }
  return legs;
}

}  // namespace

std::optional<BodyTiming> chooseTiming(const Scenario& scenario, const ContactSchedule& schedule,
                                       const TimedPath& path, const GroundCells& cells) {
  const int N = schedule.intervalCount();
  const double dt = scenario.gait.dt, L = path.length(), T = N * dt;
  const GroundInReach ground(scenario, path, cells);
  const std::vector<std::vector<int>> legs = legsAtKnots(scenario, schedule);
  // The minimum-jerk timing serves when each run's box at its middle holds
  // ground, as the snapping asks: every plan it gave stays as it was.
  const BodyTiming& minimum_jerk = path.timing();
  if (scenario.gait.optimizesDurations()) return minimum_jerk;  // the optimizer times the phases
  const std::vector<ContactRun>& runs = schedule.runs();
  if (std::all_of(runs.begin(), runs.end(), [&](const ContactRun& run) {
        return ground.at(run.leg, minimum_jerk.progress(run.middleTime(dt)));
      }))
    return minimum_jerk;

  // The grid: σ = k δσ, v = n δv, a = m δa, so that an interval moves
  // σ_{i+1} − σ_i = v_i Δt + a_i Δt²/2 = (2n + m) δσ.
  const double a_max = scenario.environment.friction * scenario.environment.gravity;
  const int K = static_cast<int>(std::max(std::ceil(L / kProgressStep), std::ceil(L / (0.5 * a_max * dt * dt))));
  const double step = L / K, da = 2.0 * step / (dt * dt), dv = da * dt;
  const int q = static_cast<int>(std::floor(a_max / da));
  const int n_max = static_cast<int>(std::floor(std::min(kSpeedFactor * L / T, std::sqrt(a_max * L)) / dv));
  const std::size_t speeds = static_cast<std::size_t>(n_max + 1), states = static_cast<std::size_t>(K + 1) * speeds;
  if (q < 1 || n_max < 1 || static_cast<double>(states) * (N + 1) > kMaxTimingStates) return minimum_jerk;

  // Whether knot i's legs have ground at σ = k δσ, each leg asked once per k.
  std::vector<std::vector<std::int8_t>> leg_ground(static_cast<std::size_t>(schedule.legCount()),
                                                   std::vector<std::int8_t>(static_cast<std::size_t>(K + 1), -1));
  const auto hasGround = [&](int i, int k) {
    for (const int leg : legs[static_cast<std::size_t>(i)]) {
      std::int8_t& known = leg_ground[static_cast<std::size_t>(leg)][static_cast<std::size_t>(k)];
      if (known < 0) known = ground.at(leg, k * step) ? 1 : 0;
      if (!known) return false;
    }
    return true;
  };

  constexpr float kUnreached = std::numeric_limits<float>::infinity();
  const auto index = [&](int k, int n) { return static_cast<std::size_t>(k) * speeds + static_cast<std::size_t>(n); };
  std::vector<float> cost(states, kUnreached), next(states);
  std::vector<std::int8_t> choice(states * static_cast<std::size_t>(N + 1));  // the m that reached each state
  cost[index(0, 0)] = 0.0f;
  for (int i = 0; i < N; ++i) {
    std::fill(next.begin(), next.end(), kUnreached);
    const double target = minimum_jerk.progress((i + 1) * dt);
    // The speed at knot i + 1 the acceleration bound leaves from either end.
    const double t_next = (i + 1) * dt;
    const int n_next = std::min(n_max, static_cast<int>(std::floor(a_max * std::min(t_next, T - t_next) / dv + 1e-9)));
    std::int8_t* reached = choice.data() + states * static_cast<std::size_t>(i + 1);
    for (int k = 0; k <= K; ++k)
      for (int n = 0; n <= n_max; ++n) {
        const float here = cost[index(k, n)];
        if (here == kUnreached) continue;
        for (int m = std::max(-q, -n); m <= q && n + m <= n_next; ++m) {
          const int k2 = k + 2 * n + m, n2 = n + m;
          if (k2 > K || !hasGround(i + 1, k2)) continue;
          const double miss = k2 * step - target;
          const float total = here + static_cast<float>(miss * miss);
          if (total < next[index(k2, n2)]) next[index(k2, n2)] = total, reached[index(k2, n2)] = static_cast<std::int8_t>(m);
        }
      }
    cost.swap(next);
  }
  if (cost[index(K, 0)] == kUnreached) return std::nullopt;

  std::vector<double> progress(static_cast<std::size_t>(N + 1)), speed(static_cast<std::size_t>(N + 1)),
      acceleration(static_cast<std::size_t>(N));
  int k = K, n = 0;
  for (int i = N; i > 0; --i) {
    progress[static_cast<std::size_t>(i)] = k * step;
    speed[static_cast<std::size_t>(i)] = n * dv;
    const int m = choice[states * static_cast<std::size_t>(i) + index(k, n)];
    acceleration[static_cast<std::size_t>(i - 1)] = m * da;
    n -= m;
    k -= 2 * n + m;
  }
  progress.front() = 0.0;
  progress.back() = L;
  return BodyTiming::piecewise(std::move(progress), std::move(speed), std::move(acceleration), dt);
}

}  // namespace kleg
