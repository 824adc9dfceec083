#include "kleg/core/terrain_pass/timing_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "kleg/core/model/rotation.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/stones_terrain.h"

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

/// On stepping stones, where a leg's nominal foothold (its hip's place
/// beside the pose at a progress along the path) stands: on a stone,
/// planner.stone_margin inside its edge, at some distance from the stone's
/// middle (a circle's centre, a polygon's mean corner), or on none.
class FootOnStone {
 public:
  FootOnStone(const Scenario& scenario, const TimedPath& path, const StonesTerrain& stones)
      : scenario_(scenario), path_(path), stones_(stones) {}

  /// The squared distance from the stone's middle [m²]; infinite off the stones.
  double offMiddle(int leg, double sigma) const {
    const Eigen::Vector2d p = hip(leg, sigma);
    const int k = stones_.stoneAt(p);
    if (k < 0) return kOff;
    const Stone& stone = stones_.stones()[static_cast<std::size_t>(k)];
    if (stone.inside(p) < scenario_.planner.stone_margin) return kOff;
    Eigen::Vector2d middle = stone.center;
    if (stone.shape == Stone::Shape::polygon) {
      middle.setZero();
      for (const Eigen::Vector2d& v : stone.vertices) middle += v / static_cast<double>(stone.vertices.size());
    }
    return (p - middle).squaredNorm();
  }
  /// How far the nominal foothold lies from the room planner.stone_margin
  /// inside the nearest stone [m]; 0 on it.
  double missed(int leg, double sigma) const {
    const Eigen::Vector2d p = hip(leg, sigma);
    const Stone& nearest = stones_.stones()[static_cast<std::size_t>(stones_.nearestStone(p).first)];
    return (nearestPoint(nearest.insetPolygon(scenario_.planner.stone_margin), p) - p).norm();
  }

  static constexpr double kOff = std::numeric_limits<double>::infinity();

 private:
  Eigen::Vector2d hip(int leg, double sigma) const {
    const Leg& l = scenario_.robot.legs[static_cast<std::size_t>(leg)];
    return path_.pointAt(sigma).head<2>() +
           yawRotation(path_.yawAt(sigma)).topLeftCorner<2, 2>() * l.nominal.head<2>();
  }

  const Scenario& scenario_;
  const TimedPath& path_;
  const StonesTerrain& stones_;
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

/// The legs whose run has its middle at each knot 0 … N (`at_knot`) and
/// half way through each interval 0 … N − 1 (`at_half`).
struct RunMiddles {
  std::vector<std::vector<int>> at_knot, at_half;
};

RunMiddles runMiddles(const ContactSchedule& schedule) {
  const int N = schedule.intervalCount();
  RunMiddles middles{std::vector<std::vector<int>>(static_cast<std::size_t>(N + 1)),
                     std::vector<std::vector<int>>(static_cast<std::size_t>(N))};
  for (const ContactRun& run : schedule.runs()) {
    const int twice = run.first + run.last + 1;  // t_mid in half intervals
    if (twice % 2 == 0) middles.at_knot[static_cast<std::size_t>(twice / 2)].push_back(run.leg);
    else middles.at_half[static_cast<std::size_t>(twice / 2)].push_back(run.leg);
  }
  return middles;
}

/// On stones, the minimum-jerk timing is kept while every run's nominal
/// foothold lies within this many of its leg's reach b^x of room on a stone:
/// farther, the stone search would move the foot most of the way to the
/// edge of its reach box (and skip stones to keep up with the body), a
/// start the NLP has little room to mend.
constexpr double kSteppingMiss = 0.25;

/// How much more a nominal foothold away from its stone's middle costs the
/// stepping search than the body away from the minimum-jerk knots, per m².
constexpr double kCentering = 1.0e3;

/// The dynamic program over the knots (timing_search.h); with `feet`, every
/// run's nominal foothold at its middle stands on a stone too, as near its
/// middle as the grid allows (kCentering). The
/// minimum-jerk timing when the grid cannot be laid, nothing when no
/// profile of the grid serves.
std::optional<BodyTiming> searchTiming(const Scenario& scenario, const ContactSchedule& schedule,
                                       const TimedPath& path, const GroundInReach& ground,
                                       const FootOnStone* feet) {
  const int N = schedule.intervalCount();
  const double dt = scenario.gait.dt, L = path.length(), T = N * dt;
  const std::vector<std::vector<int>> legs = legsAtKnots(scenario, schedule);
  const BodyTiming& minimum_jerk = path.timing();

  // The grid: σ = k δσ, v = n δv, a = m δa, so that an interval moves
  // σ_{i+1} − σ_i = v_i Δt + a_i Δt²/2 = (2n + m) δσ, and half of one
  // v_i Δt/2 + a_i Δt²/8 = (n + m/4) δσ.
  const double a_max = scenario.environment.friction * scenario.environment.gravity;
  const int K = static_cast<int>(std::max(std::ceil(L / kProgressStep), std::ceil(L / (0.5 * a_max * dt * dt))));
  const double step = L / K, da = 2.0 * step / (dt * dt), dv = da * dt;
  const int q = static_cast<int>(std::floor(a_max / da));
  const int n_max = static_cast<int>(std::floor(std::min(kSpeedFactor * L / T, std::sqrt(a_max * L)) / dv));
  const std::size_t speeds = static_cast<std::size_t>(n_max + 1), states = static_cast<std::size_t>(K + 1) * speeds;
  if (q < 1 || n_max < 1 || static_cast<double>(states) * (N + 1) > kMaxTimingStates) return minimum_jerk;

  // Whether knot i's legs have ground at σ = k δσ, each leg asked once per k.
  const std::size_t leg_count = static_cast<std::size_t>(schedule.legCount());
  std::vector<std::vector<std::int8_t>> leg_ground(leg_count, std::vector<std::int8_t>(static_cast<std::size_t>(K + 1), -1));
  const auto hasGround = [&](int i, int k) {
    for (const int leg : legs[static_cast<std::size_t>(i)]) {
      std::int8_t& known = leg_ground[static_cast<std::size_t>(leg)][static_cast<std::size_t>(k)];
      if (known < 0) known = ground.at(leg, k * step) ? 1 : 0;
      if (!known) return false;
    }
    return true;
  };
  // Where the nominal footholds of the runs with their middle in interval i
  // (at knot i + 1 or half way to it) stand, asked once per leg and quarter
  // step (σ = j δσ/4): the cost of their distances from their stones'
  // middles, infinite when one is off the stones.
  const RunMiddles middles = runMiddles(schedule);
  std::vector<std::vector<float>> leg_stone(
      feet ? leg_count : 0, std::vector<float>(static_cast<std::size_t>(4 * K + 1), -1.0f));
  const auto offMiddles = [&](const std::vector<int>& at, int quarter) {
    float total = 0.0f;
    for (const int leg : at) {
      float& known = leg_stone[static_cast<std::size_t>(leg)][static_cast<std::size_t>(quarter)];
      if (known < 0.0f) known = static_cast<float>(kCentering * feet->offMiddle(leg, 0.25 * quarter * step));
      total += known;
    }
    return total;
  };
  const auto middlesCost = [&](int i, int k, int n, int m, int k2) {
    if (!feet) return 0.0f;
    const int half = 4 * (k + n) + m;  // quarter steps half way through the interval
    if (half < 0 || half > 4 * K) return std::numeric_limits<float>::infinity();
    return offMiddles(middles.at_half[static_cast<std::size_t>(i)], half) +
           offMiddles(middles.at_knot[static_cast<std::size_t>(i + 1)], 4 * k2);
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
          const float stand = middlesCost(i, k, n, m, k2);
          if (stand == std::numeric_limits<float>::infinity()) continue;
          const double miss = k2 * step - target;
          const double change = feet ? m * dv : 0.0;  // on stones, a steady walk
          const float total = here + stand + static_cast<float>(miss * miss + change * change);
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

}  // namespace

std::optional<BodyTiming> chooseTiming(const Scenario& scenario, const ContactSchedule& schedule,
                                       const TimedPath& path, const GroundCells& cells) {
  const double dt = scenario.gait.dt;
  const GroundInReach ground(scenario, path, cells);
  const BodyTiming& minimum_jerk = path.timing();
  if (scenario.gait.optimizesDurations()) return minimum_jerk;  // the optimizer times the phases
  const std::vector<ContactRun>& runs = schedule.runs();
  // The minimum-jerk timing serves when each run's box at its middle holds
  // ground, as the snapping asks, and on stones when each run's nominal
  // foothold there lies near room on a stone: every plan it gave stays as
  // it was.
  const bool ground_at_middles = std::all_of(runs.begin(), runs.end(), [&](const ContactRun& run) {
    return ground.at(run.leg, minimum_jerk.progress(run.middleTime(dt)));
  });
  const auto* stones = dynamic_cast<const StonesTerrain*>(scenario.environment.terrain.get());
  const std::optional<FootOnStone> feet =
      stones ? std::optional<FootOnStone>(FootOnStone(scenario, path, *stones)) : std::nullopt;
  const bool feet_near_stones = !feet || std::all_of(runs.begin(), runs.end(), [&](const ContactRun& run) {
    const Leg& leg = scenario.robot.legs[static_cast<std::size_t>(run.leg)];
    return feet->missed(run.leg, minimum_jerk.progress(run.middleTime(dt))) <= kSteppingMiss * leg.range.x();
  });
  if (ground_at_middles && feet_near_stones) return minimum_jerk;
  // On stones, a timing that steps where the stones are, when there is one;
  // else the stone search moves the footholds of the minimum-jerk timing.
  if (!feet_near_stones)
    if (std::optional<BodyTiming> stepping = searchTiming(scenario, schedule, path, ground, &*feet)) return stepping;
  if (ground_at_middles) return minimum_jerk;
  return searchTiming(scenario, schedule, path, ground, nullptr);
}

}  // namespace kleg
