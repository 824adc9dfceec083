#include "kleg/core/terrain_pass/foothold_snapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "kleg/core/input/error.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/foothold_heights.h"
#include "kleg/core/terrain_pass/knot_reach.h"
#include "kleg/core/terrain_pass/pass_text.h"

namespace kleg {
namespace {

/// Footholds whose CoM heights miss by less than this fit [m].
constexpr double kHeightTolerance = 1e-9;

class RunFootholds {
 public:
  RunFootholds(const Scenario& scenario, const ContactSchedule& schedule, const ReferencePath& path,
               const GroundCells& cells)
      : reach_(scenario, schedule, path), cells_(cells) {}

  std::optional<SnappedFoothold> snap(const ContactRun& run) const;
  /// The foothold cell nearest the run's nominal place within `kSearch` reach
  /// boxes of it, for a run the written timing leaves without ground.
  std::optional<SnappedFoothold> nearest(const ContactRun& run) const;
  std::string refusal(const ContactRun& run) const;
  /// With optimized swings: footholds moved to other cells until every knot's
  /// feet fit one CoM height (foothold_heights.h), as far as the cells allow.
  void fitHeights(std::vector<SnappedFoothold>& snapped) const;

 private:
  /// The foothold at cell centre p of the run, its box grown in the reach of the leg.
  SnappedFoothold footholdAt(const ContactRun& run, const Eigen::Vector2d& p) const;
  bool hasFoothold(const KnotReach& box) const;
  /// The refused ground along the walk through p: its two edges, found in
  /// steps of half a cell along `direction` from p (which lies on it).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> refusedStretch(const Eigen::Vector2d& p,
                                                             const Eigen::Vector2d& direction) const;

  RunReach reach_;
  const GroundCells& cells_;
};

/// As the planner's check asks it (traversability.h): a cell under some point
/// of the box, the points a cell length apart.
bool RunFootholds::hasFoothold(const KnotReach& box) const {
  const Eigen::Vector2d& half = box.half;
  const int nx = std::max(1, static_cast<int>(std::ceil(2.0 * half.x() / kCellSize)));
  const int ny = std::max(1, static_cast<int>(std::ceil(2.0 * half.y() / kCellSize)));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const Eigen::Vector2d u(half.x() * (2.0 * i / nx - 1.0), half.y() * (2.0 * j / ny - 1.0));
      if (cells_.footholdAllowed(cells_.cellAt(box.center + box.R * u))) return true;
    }
  return false;
}

/// The foot stands still through the run, and the NLP keeps it in the leg's
/// reach box at every knot first … last of it: the foothold is the nominal
/// place moved to the nearest foothold cell in the reach box at the middle of
/// the run when that lies in every knot's box, else the nearest foothold cell
/// that does, else (the NLP may still move the body) the first. Nothing when
/// the box at the middle holds no foothold cell.
std::optional<SnappedFoothold> RunFootholds::snap(const ContactRun& run) const {
  const Leg& leg = reach_.legOf(run);
  const Eigen::Vector2d half = leg.range.head<2>();
  const double t_mid = run.middleTime(reach_.dt()), psi = reach_.path().yaw(t_mid);
  const Eigen::Vector2d target = reach_.nominal(run);
  const std::vector<KnotReach> boxes = reach_.boxesOf(run);
  const auto inEvery = [&](const Eigen::Vector2d& p) {
    return std::all_of(boxes.begin(), boxes.end(), [&](const KnotReach& b) { return b.holds(p); });
  };

  std::optional<Eigen::Vector2d> snapped = cells_.nearestFoothold(target, target, psi, half);
  if (!snapped) return std::nullopt;
  if (!inEvery(*snapped)) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2i& cell : cells_.cellsWithin(boxes.front().center, boxes.front().yaw, half)) {
      const Eigen::Vector2d p = cells_.center(cell);
      if (!cells_.footholdAllowed(cell) || !inEvery(p)) continue;
      const double d = (p - target).squaredNorm();
      if (d < nearest) nearest = d, snapped = p;
    }
  }
  return footholdAt(run, *snapped);
}

/// A foot standing on a low tread and one landing on (or standing on) a
/// higher one may ask CoM heights that no single one meets: then one of the
/// two footholds moves to the cell of the reach box at its middle that best
/// closes the miss over all knots (in every knot's box where one does, else
/// nearest its nominal place; the NLP may shift the body), as long as the
/// total miss shrinks.
void RunFootholds::fitHeights(std::vector<SnappedFoothold>& snapped) const {
  constexpr int kMaxMoves = 64;  // each move closes some miss; a bound on ground no move helps
  const FootHeights heights(reach_.scenario(), reach_.schedule());
  std::vector<Eigen::Vector3d> feet;
  for (const SnappedFoothold& f : snapped) feet.push_back(f.position);
  const std::vector<ContactRun>& runs = reach_.schedule().runs();
  const Terrain& terrain = *reach_.scenario().environment.terrain;
  for (int move = 0; move < kMaxMoves; ++move) {
    int high = -1, low = -1;
    int knot = 0;
    while (knot < heights.knotCount() && heights.miss(knot, feet, &high, &low) <= kHeightTolerance) ++knot;
    if (knot == heights.knotCount()) return;
    const double now = heights.totalMiss(feet);
    // The best cell: the smallest total miss, then in every box, then nearest its nominal place.
    std::tuple<double, bool, double> best{now - kHeightTolerance, true, 0.0};
    int best_run = -1;
    Eigen::Vector2d best_p;
    for (const int r : {high, low}) {
      const ContactRun& run = runs[static_cast<std::size_t>(r)];
      const Leg& leg = reach_.legOf(run);
      const Eigen::Vector2d half = leg.range.head<2>();
      const Eigen::Vector2d target = reach_.nominal(run);
      const std::vector<KnotReach> boxes = reach_.boxesOf(run);
      std::vector<Eigen::Vector3d> trial = feet;
      for (const Eigen::Vector2i& cell : cells_.cellsWithin(target, reach_.path().yaw(run.middleTime(reach_.dt())), half)) {
        if (!cells_.footholdAllowed(cell)) continue;
        const Eigen::Vector2d p = cells_.center(cell);
        trial[static_cast<std::size_t>(r)] = Eigen::Vector3d(p.x(), p.y(), terrain.height(p.x(), p.y()));
        const bool outside =
            !std::all_of(boxes.begin(), boxes.end(), [&](const KnotReach& b) { return b.holds(p); });
        const std::tuple<double, bool, double> score{heights.totalMiss(trial), outside, (p - target).norm()};
        if (score < best) best = score, best_run = r, best_p = p;
      }
    }
    if (best_run < 0) return;
    snapped[static_cast<std::size_t>(best_run)] = footholdAt(runs[static_cast<std::size_t>(best_run)], best_p);
    feet[static_cast<std::size_t>(best_run)] = snapped[static_cast<std::size_t>(best_run)].position;
  }
}

SnappedFoothold RunFootholds::footholdAt(const ContactRun& run, const Eigen::Vector2d& p) const {
  const Leg& leg = reach_.legOf(run);
  const double psi = reach_.path().yaw(run.middleTime(reach_.dt()));
  const Eigen::Vector2d target = reach_.nominal(run);
  // The box may reach as far as the leg does, in world axes.
  const Eigen::Vector2d reach = yawRotation(psi).topLeftCorner<2, 2>().cwiseAbs() * leg.range.head<2>();
  const Terrain& terrain = *reach_.scenario().environment.terrain;
  SnappedFoothold foothold;
  foothold.position = Eigen::Vector3d(p.x(), p.y(), terrain.height(p.x(), p.y()));
  foothold.region = cells_.footholdBox(p, reach);
  foothold.moved = (p - target).norm();
  return foothold;
}

std::optional<SnappedFoothold> RunFootholds::nearest(const ContactRun& run) const {
  constexpr double kSearch = 4.0;  // reach boxes: a gap is crossed within a few strides
  const Leg& leg = reach_.legOf(run);
  const double psi = reach_.path().yaw(run.middleTime(reach_.dt()));
  const Eigen::Vector2d target = reach_.nominal(run);
  const std::optional<Eigen::Vector2d> snapped =
      cells_.nearestFoothold(target, target, psi, kSearch * leg.range.head<2>());
  if (!snapped) return std::nullopt;
  SnappedFoothold foothold = footholdAt(run, *snapped);
  foothold.left_to_timing = refusal(run);
  return foothold;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> RunFootholds::refusedStretch(const Eigen::Vector2d& p,
                                                                         const Eigen::Vector2d& direction) const {
  // Over a gap the terrain's own test gives its edges exactly; other refused
  // ground (steep, near a region) shows in the cells.
  const Terrain& terrain = *reach_.scenario().environment.terrain;
  const bool gap = !terrain.footholdAllowed(p.x(), p.y());
  const GroundBox& area = cells_.area();
  const auto refused = [&](const Eigen::Vector2d& q) {
    if (!area.contains(q)) return false;
    return gap ? !terrain.footholdAllowed(q.x(), q.y()) : !cells_.footholdAllowed(cells_.cellAt(q));
  };
  const double step = 0.5 * kCellSize;
  const auto edge = [&](double sign) {
    double inside = 0.0;
    while (refused(p + sign * (inside + step) * direction)) inside += step;
    double outside = inside + step;
    for (int k = 0; k < 30; ++k) {
      const double middle = 0.5 * (inside + outside);
      (refused(p + sign * middle * direction) ? inside : outside) = middle;
    }
    return Eigen::Vector2d(p + sign * inside * direction);
  };
  return {edge(-1.0), edge(1.0)};
}

/// Why a run has no foothold: the knots at which the leg's reach holds no
/// foothold cell at all, the refused ground under it, and how long the leg
/// would have to be in the air to pass over it; or, when every knot's box
/// holds some, that the foot cannot stay on one side for the whole run.
std::string RunFootholds::refusal(const ContactRun& run) const {
  const Leg& leg = reach_.legOf(run);
  const Eigen::Vector2d half = leg.range.head<2>();
  const std::string where = "no foothold for leg " + leg.name + ", on the ground from t = " +
                            shortNumber(run.first * reach_.dt()) + " to " + shortNumber((run.last + 1) * reach_.dt()) + " s";
  // The knot of the run whose box holds no foothold nearest its middle (the
  // middle itself when only the box there holds none).
  int blocked = -1;
  const int middle = static_cast<int>(std::floor(run.middleTime(reach_.dt()) / reach_.dt()));
  for (int i = run.first; i <= run.last; ++i)
    if (!hasFoothold(reach_.at(run.leg, i)) && (blocked < 0 || std::abs(i - middle) < std::abs(blocked - middle)))
      blocked = i;
  if (blocked < 0) blocked = std::clamp(middle, run.first, run.last);
  // The walk's direction there, for the extent of the refused ground along it.
  const int knot = blocked;
  const KnotReach box = reach_.at(run.leg, knot);
  Eigen::Vector2d direction = reach_.path().velocity(knot * reach_.dt()).head<2>();
  direction = direction.norm() > 0.0 ? direction.normalized() : box.R.col(0);
  const Eigen::Vector2d local = box.R.transpose() * direction;
  const double reach = 2.0 * (half.cwiseProduct(local.cwiseAbs())).sum();  // the box's extent along the walk

  // The whole stretch of knots over which this leg's reach holds no foothold.
  const int N = reach_.schedule().intervalCount();
  int from = blocked, to = blocked;
  while (from > 0 && !hasFoothold(reach_.at(run.leg, from - 1))) --from;
  while (to < N && !hasFoothold(reach_.at(run.leg, to + 1))) ++to;
  const auto [near, far] = refusedStretch(box.center, direction);
  const double width = (far - near).norm();
  const Terrain& terrain = *reach_.scenario().environment.terrain;
  const std::string what = terrain.footholdAllowed(box.center.x(), box.center.y()) ? "the refused ground" : "the gap";
  // The leg must be off the ground on intervals from … to (the knot of an
  // interval is its first), (to − from + 1)Δt in all.
  const double air = (std::min(to, N - 1) - from + 1) * reach_.dt();
  int longest = 0;
  for (int i = 0, up = 0; i < N; ++i) {
    up = reach_.schedule().inContact(i, run.leg) ? 0 : up + 1;
    longest = std::max(longest, up);
  }
  std::string needed = "a swing of " + leg.name + " over those " + shortNumber(air) + " s";
  if (longest * reach_.dt() < air - 1e-9)
    needed += " (its longest swing lasts " + shortNumber(longest * reach_.dt()) + " s: a longer gait.pattern.swing)";
  return where + ": from t = " + shortNumber(from * reach_.dt()) + " to " + shortNumber(std::min(to + 1, N) * reach_.dt()) +
          " s its reach box lies wholly over refused ground (" +
          cells_.whyRefused(cells_.cellsWithin(box.center, box.yaw, half)) + "), " + what + " from " + groundPoint(near) +
          " to " + groundPoint(far) + ", " + shortNumber(width) + " m along the walk, wider than the " +
          shortNumber(reach) + " m the leg reaches; to cross it " + leg.name +
          " must be in the air then: " + needed + ", or a flight phase over " + what;
}

}  // namespace

std::vector<SnappedFoothold> snapFootholds(const Scenario& scenario, const ContactSchedule& schedule,
                                           const ReferencePath& path, const GroundCells& cells) {
  const RunFootholds footholds(scenario, schedule, path, cells);
  std::vector<SnappedFoothold> snapped;
  for (const ContactRun& run : schedule.runs()) {
    std::optional<SnappedFoothold> foothold = footholds.snap(run);
    if (!foothold && scenario.gait.optimizesDurations()) foothold = footholds.nearest(run);
    if (!foothold) throw InputError(scenario.where("environment"), "environment", footholds.refusal(run));
    snapped.push_back(*foothold);
  }
  if (scenario.robot.optimizesSwings()) footholds.fitHeights(snapped);
  return snapped;
}

std::optional<std::string> missingFoothold(const Scenario& scenario, const ContactSchedule& schedule,
                                           const ReferencePath& path, const GroundCells& cells) {
  const RunFootholds footholds(scenario, schedule, path, cells);
  for (const ContactRun& run : schedule.runs())
    if (!footholds.snap(run)) return footholds.refusal(run);
  return std::nullopt;
}

}  // namespace kleg
