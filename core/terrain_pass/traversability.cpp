#include "kleg/core/terrain_pass/traversability.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <array>
#include <cmath>

#include "kleg/core/model/rotation.h"
#include "kleg/core/terrain_pass/pass_text.h"

namespace kleg {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether the segments [a, b] and [c, d] cross properly (each has the ends of
/// the other strictly on either side). Segments that only touch have an end on
/// the other, at distance 0, which the vertex–edge distances below see.
bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

/// Distance from the rectangle {middle + R u : |u_x| ≤ half_x, |u_y| ≤ half_y}
/// to a no-go region, 0 or less when they meet. A circle: the distance from its
/// centre to the nearest point of the rectangle, minus the radius. A polygon:
/// they meet when a vertex of one lies in the other or two edges cross;
/// otherwise the distance is attained between a vertex of one and an edge of
/// the other.
double rectangleDistance(const NoGoRegion& region, const Eigen::Vector2d& middle, const Eigen::Matrix2d& R,
                         const Eigen::Vector2d& half) {
  const auto toBox = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return R.transpose() * (p - middle); };
  const auto boxGap = [&](const Eigen::Vector2d& u) { return (u - u.cwiseMax(-half).cwiseMin(half)).norm(); };
  if (region.shape() == NoGoRegion::Shape::circle) return boxGap(toBox(region.center())) - region.radius();

  const std::array<Eigen::Vector2d, 4> corners{
      middle + R * Eigen::Vector2d(-half.x(), -half.y()), middle + R * Eigen::Vector2d(half.x(), -half.y()),
      middle + R * Eigen::Vector2d(half.x(), half.y()), middle + R * Eigen::Vector2d(-half.x(), half.y())};
  double nearest = kInfinity;
  for (const Eigen::Vector2d& corner : corners) {
    const double d = region.distance(corner.x(), corner.y());
    if (d <= 0.0) return d;
    nearest = std::min(nearest, d);
  }
  const auto& v = region.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double d = boxGap(toBox(v[i]));
    if (d <= 0.0) return 0.0;
    nearest = std::min(nearest, d);
    const Eigen::Vector2d& next = v[(i + 1) % v.size()];
    for (std::size_t k = 0; k < corners.size(); ++k)
      if (segmentsCross(v[i], next, corners[k], corners[(k + 1) % corners.size()])) return 0.0;
  }
  return nearest;
}

}  // namespace

double reachRadius(const Robot& robot) {
  double radius = 0.0;
  for (const Leg& leg : robot.legs)
    radius = std::max(radius, leg.nominal.head<2>().norm() + leg.range.head<2>().norm());
  return radius;
}

std::vector<Eigen::Vector2d> Traversability::samples(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                                                     double spacing) {
  const Eigen::Vector2d size = upper - lower;
  const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / spacing)));
  const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / spacing)));
  std::vector<Eigen::Vector2d> points;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      points.push_back(lower + Eigen::Vector2d(size.x() * i / nx, size.y() * j / ny));
  return points;
}

Traversability::Traversability(const Robot& robot, const PlannerSettings& limits, std::vector<NoGoRegion> no_go,
                               std::shared_ptr<const GroundCells> cells)
    : limits_(limits), no_go_(std::move(no_go)), cells_(std::move(cells)) {
  box_lower_ = Eigen::Vector2d::Constant(kInfinity);
  box_upper_ = Eigen::Vector2d::Constant(-kInfinity);
  Eigen::Vector2d feet_lower = box_lower_, feet_upper = box_upper_;
  double vertical_reach = kInfinity;
  for (const Leg& leg : robot.legs) {
    leg_names_.push_back(leg.name);
    const Eigen::Vector2d nominal = leg.nominal.head<2>(), range = leg.range.head<2>();
    box_lower_ = box_lower_.cwiseMin(nominal - range);
    box_upper_ = box_upper_.cwiseMax(nominal + range);
    feet_lower = feet_lower.cwiseMin(nominal);
    feet_upper = feet_upper.cwiseMax(nominal);
    vertical_reach = std::min(vertical_reach, 2.0 * leg.range.z());
    reach_samples_.push_back(samples(nominal - range, nominal + range, kCellSize));
  }
  vertical_reach_ = vertical_reach;
  max_step_ = limits_.step_reach_share * vertical_reach;
  trunk_lower_ = feet_lower.cwiseMin(Eigen::Vector2d::Zero());
  trunk_upper_ = feet_upper.cwiseMax(Eigen::Vector2d::Zero());
  reach_radius_ = reachRadius(robot);
  body_middle_ = 0.5 * (box_lower_ + box_upper_);
  body_samples_ = samples(box_lower_ - body_middle_, box_upper_ - body_middle_, kBodySampleSpacing);
  foot_samples_ = samples(feet_lower, feet_upper, kBodySampleSpacing);
}

PoseCheck Traversability::check(double x, double y, double yaw) const {
  const Eigen::Vector2d com(x, y);
  // Near more than one relaxed end, the least clearance of theirs.
  std::optional<double> relaxed;
  for (const RelaxedEnd& end : relaxed_ends_)
    if ((com - end.where).norm() <= reach_radius_) relaxed = std::min(relaxed.value_or(end.clearance), end.clearance);
  if (relaxed) return checkWith(x, y, yaw, BodyExtent::trunk, *relaxed, timing_ != nullptr);
  return checkWith(x, y, yaw, BodyExtent::reach, limits_.body_clearance, timing_ != nullptr);
}

PoseCheck Traversability::checkEnd(double x, double y, double yaw) const {
  return checkWith(x, y, yaw, BodyExtent::trunk, 0.0, false);
}

void Traversability::relaxNear(double x, double y, double yaw) {
  const double distance = regionDistance({x, y}, yawRotation(yaw).topLeftCorner<2, 2>(), BodyExtent::trunk);
  relaxed_ends_.push_back({{x, y}, std::clamp(distance, 0.0, limits_.body_clearance)});
}

double Traversability::regionDistance(const Eigen::Vector2d& com, const Eigen::Matrix2d& R, BodyExtent extent) const {
  const bool trunk = extent == BodyExtent::trunk;
  const Eigen::Vector2d lower = trunk ? trunk_lower_ : box_lower_, upper = trunk ? trunk_upper_ : box_upper_;
  const Eigen::Vector2d center = com + R * (0.5 * (lower + upper)), half = 0.5 * (upper - lower);
  double nearest = std::numeric_limits<double>::infinity();
  for (const NoGoRegion& region : no_go_) nearest = std::min(nearest, rectangleDistance(region, center, R, half));
  return nearest;
}

PoseCheck Traversability::checkWith(double x, double y, double yaw, BodyExtent extent, double clearance,
                                    bool timed) const {
  const Eigen::Matrix2d R = yawRotation(yaw).topLeftCorner<2, 2>();
  const Eigen::Vector2d com(x, y);
  const GroundCells& cells = *cells_;

  const Eigen::Vector2d middle = com + R * body_middle_;
  // An end's trunk (clearance 0) may touch a region, to rounding, not enter it.
  constexpr double kTouching = 1e-9;  // [m]
  if (const double d = regionDistance(com, R, extent); clearance > 0.0 ? d < clearance : d < -kTouching)
    return {PoseProblem::no_go, -1, d, extent, clearance};

  // The plane h ≈ a + g·u through the heights under the box. The samples form
  // a grid symmetric about the box middle, so Σu = 0 and Σ u_x u_y = 0, and
  // least squares gives g_x = Σ u_x h / Σ u_x², likewise g_y.
  Eigen::Vector2d moment = Eigen::Vector2d::Zero(), spread = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& u : body_samples_) {
    moment += u * cells.height(cells.cellAt(middle + R * u));
    spread += u.cwiseProduct(u);
  }
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  for (int a = 0; a < 2; ++a)
    if (spread[a] > 0.0) gradient[a] = moment[a] / spread[a];
  if (gradient.norm() > limits_.max_body_slope) return {PoseProblem::slope, -1, gradient.norm()};

  double low = kInfinity, high = -kInfinity;
  for (const Eigen::Vector2d& u : foot_samples_) {
    const double h = cells.height(cells.cellAt(com + R * u));
    low = std::min(low, h);
    high = std::max(high, h);
  }
  if (high - low > max_step_) return {PoseProblem::step, -1, high - low};

  std::size_t missing = 0;
  while (missing < reach_samples_.size() && hasFoothold(missing, com, R)) ++missing;
  if (missing == reach_samples_.size()) return {};
  if (!timed) return {PoseProblem::no_foothold, static_cast<int>(missing), 0.0};

  // Some leg finds no ground: the pose still serves when, on an interval
  // around the time the walk gets here, every leg down then does.
  std::vector<char> found(reach_samples_.size(), 1);
  for (std::size_t leg = missing; leg < reach_samples_.size(); ++leg) found[leg] = hasFoothold(leg, com, R);
  const auto [first, last] = timing_->intervalsNear(com);
  for (int i = first; i <= last; ++i) {
    const std::vector<int>& down = timing_->legsDown(i);
    if (std::all_of(down.begin(), down.end(), [&](int leg) { return found[static_cast<std::size_t>(leg)] != 0; }))
      return {};
  }
  // Name a leg down at the time itself that finds none, else the first.
  for (int leg : timing_->legsDown(timing_->intervalAt(com)))
    if (!found[static_cast<std::size_t>(leg)]) return {PoseProblem::no_foothold, leg, 0.0};
  return {PoseProblem::no_foothold, static_cast<int>(missing), 0.0};
}

bool Traversability::hasFoothold(std::size_t leg, const Eigen::Vector2d& com, const Eigen::Matrix2d& R) const {
  const auto& reach = reach_samples_[leg];
  return std::any_of(reach.begin(), reach.end(),
                     [&](const Eigen::Vector2d& u) { return cells_->footholdAllowed(cells_->cellAt(com + R * u)); });
}

std::string Traversability::describe(const PoseCheck& c, const Eigen::Vector2d& where, double yaw) const {
  const std::string at = " at " + groundPoint(where);
  switch (c.problem) {
    case PoseProblem::none:
      return "the pose" + at + " is traversable";
    case PoseProblem::no_go: {
      const std::string what = c.extent == BodyExtent::trunk ? "the trunk (the CoM and the nominal feet)"
                                                             : "the body (the legs' reach box)";
      if (c.clearance == 0.0) return what + at + " lies in a no-go region: the robot cannot stand there";
      const std::string limit = c.clearance == limits_.body_clearance
                                    ? "planner.body_clearance " + shortNumber(limits_.body_clearance)
                                    : "the " + shortNumber(c.clearance) + " the end beside it keeps";
      return what + at +
             (c.value <= 0.0 ? " overlaps a no-go region, where " + limit + " m must stay between them"
                             : " comes within " + numberBeside(c.value, c.clearance) +
                                   " m of a no-go region, closer than " + limit + " m");
    }
    case PoseProblem::slope:
      return "the body slope " + numberBeside(c.value, limits_.max_body_slope) + at +
             " exceeds planner.max_body_slope " + shortNumber(limits_.max_body_slope);
    case PoseProblem::step:
      return "the ground under the feet" + at + " differs by " + numberBeside(c.value, max_step_) +
             " m in height, more than planner.step_reach_share " + shortNumber(limits_.step_reach_share) +
             " of the legs' vertical reach " + shortNumber(vertical_reach_) + " m allows (" +
             shortNumber(max_step_) + " m)";
    case PoseProblem::no_foothold: {
      // The cells the check asked, once each.
      const Eigen::Matrix2d R = yawRotation(yaw).topLeftCorner<2, 2>();
      std::vector<Eigen::Vector2i> reach;
      for (const Eigen::Vector2d& u : reach_samples_[static_cast<std::size_t>(c.leg)])
        reach.push_back(cells_->cellAt(where + R * u));
      const auto before = [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
        return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
      };
      std::sort(reach.begin(), reach.end(), before);
      reach.erase(std::unique(reach.begin(), reach.end()), reach.end());
      return "leg " + leg_names_[static_cast<std::size_t>(c.leg)] + at + " has no foothold within reach: " +
             cells_->whyRefused(reach);
    }
  }
  return "";
}

std::optional<RefusedPose> Traversability::worstRefused(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                                        double from_yaw, double to_yaw) const {
  std::optional<RefusedPose> worst;
  const auto worse = [](const PoseCheck& a, const PoseCheck& b) {
    if (a.problem == PoseProblem::no_go) return a.value < b.value;
    return a.problem != PoseProblem::no_foothold && a.value > b.value;
  };
  const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / kCellSize)));
  for (int k = 0; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    const Eigen::Vector2d p = from + (to - from) * f;
    const double yaw = from_yaw == to_yaw ? to_yaw : from_yaw + (to_yaw - from_yaw) * f;
    const PoseCheck c = check(p.x(), p.y(), yaw);
    if (c.ok() || (worst && (c.problem != worst->check.problem || !worse(c, worst->check)))) continue;
    worst = RefusedPose{p, yaw, c};
  }
  return worst;
}

double Traversability::meanFootHeight(double x, double y, double yaw) const {
  const Eigen::Matrix2d R = yawRotation(yaw).topLeftCorner<2, 2>();
  double sum = 0.0;
  for (const Eigen::Vector2d& u : foot_samples_) sum += cells_->height(cells_->cellAt(Eigen::Vector2d(x, y) + R * u));
  return sum / static_cast<double>(foot_samples_.size());
}

}  // namespace kleg
