#include "kleg/core/terrain_pass/timed_path.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kleg {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The angle a − b brought into (−π, π].
double angleDifference(double a, double b) {
  double d = std::fmod(a - b, 2.0 * kPi);
  if (d > kPi) d -= 2.0 * kPi;
  if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

}  // namespace

TimedPath::TimedPath(const std::vector<Eigen::Vector2d>& waypoints, double horizon, double start_yaw,
                     double goal_yaw, const std::function<double(double, double, double)>& height)
    : horizon_(horizon), start_yaw_(start_yaw), goal_yaw_(goal_yaw), timing_(BodyTiming::minimumJerk(0.0, horizon)) {
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::Vector2d& w : waypoints)
    if (path.empty() || (w - path.back()).norm() > 0.0) path.push_back(w);
  std::vector<double> along{0.0};
  for (std::size_t k = 1; k < path.size(); ++k) along.push_back(along.back() + (path[k] - path[k - 1]).norm());
  length_ = along.back();

  if (length_ < kPointPathLength) {
    const Eigen::Vector2d& p = path.front();
    points_.emplace_back(p.x(), p.y(), height(p.x(), p.y(), goal_yaw));
    yaw_.push_back(goal_yaw);
    length_ = 0.0;
    return;
  }
  timing_ = BodyTiming::minimumJerk(length_, horizon);

  // Equal arc-length samples of the polyline.
  const int M = std::max(1, static_cast<int>(std::ceil(length_ / kPathSampleSpacing)));
  spacing_ = length_ / M;
  std::vector<Eigen::Vector2d> xy;
  std::size_t segment = 0;
  for (int k = 0; k <= M; ++k) {
    const double s = std::min(k * spacing_, length_);
    while (segment + 2 < path.size() && along[segment + 1] < s) ++segment;
    const double span = along[segment + 1] - along[segment];
    const double f = span > 0.0 ? std::clamp((s - along[segment]) / span, 0.0, 1.0) : 0.0;
    xy.push_back(path[segment] + f * (path[segment + 1] - path[segment]));
  }

  // Heading of the chord over ± kHeadingWindow, unwrapped.
  const int heading_half = std::max(1, static_cast<int>(std::lround(kHeadingWindow / spacing_)));
  for (int k = 0; k <= M; ++k) {
    const Eigen::Vector2d chord = xy[static_cast<std::size_t>(std::min(M, k + heading_half))] -
                                  xy[static_cast<std::size_t>(std::max(0, k - heading_half))];
    const double psi = std::atan2(chord.y(), chord.x());
    yaw_.push_back(yaw_.empty() ? psi : yaw_.back() + angleDifference(psi, yaw_.back()));
  }

  // The path starts at the start heading and ends at the goal heading, as
  // the task writes them (a rigid body's θ_0 and θ_N are those numbers): the
  // tangent's branch nearest the start heading, and the turn from each end's
  // tangent to the task's heading blended along the path, so the middle
  // follows the tangent.
  const double branch = 2.0 * kPi * std::round((start_yaw - yaw_.front()) / (2.0 * kPi));
  for (double& psi : yaw_) psi += branch;
  const double turn_start = start_yaw - yaw_.front();
  const double turn_goal = goal_yaw - yaw_.back();
  if (turn_start != 0.0 || turn_goal != 0.0) {
    for (int k = 0; k <= M; ++k) {
      const double b = MinimumJerkPath::s(static_cast<double>(k) / M);
      yaw_[static_cast<std::size_t>(k)] += turn_start * (1.0 - b) + turn_goal * b;
    }
  }

  // Height per sample, then the moving average over ± kHeightWindow with the
  // end values repeated beyond the ends.
  std::vector<double> raw;
  for (int k = 0; k <= M; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    raw.push_back(height(xy[i].x(), xy[i].y(), yaw_[i]));
  }
  const int height_half = static_cast<int>(std::lround(kHeightWindow / spacing_));
  for (int k = 0; k <= M; ++k) {
    double sum = 0.0;
    for (int j = k - height_half; j <= k + height_half; ++j) sum += raw[static_cast<std::size_t>(std::clamp(j, 0, M))];
    const std::size_t i = static_cast<std::size_t>(k);
    points_.emplace_back(xy[i].x(), xy[i].y(), sum / (2 * height_half + 1));
  }
}

TimedPath::TimedPath(const TimedPath& path, BodyTiming timing) : TimedPath(path) { timing_ = std::move(timing); }

std::pair<std::size_t, double> TimedPath::locate(double t) const {
  if (points_.size() < 2) return {0, 0.0};
  return locateAt(timing_.progress(t));
}

std::pair<std::size_t, double> TimedPath::locateAt(double arc) const {
  if (points_.size() < 2) return {0, 0.0};
  const double sigma = arc / spacing_;
  const std::size_t last = points_.size() - 2;
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(sigma))), last);
  return {k, std::clamp(sigma - static_cast<double>(k), 0.0, 1.0)};
}

Eigen::Vector3d TimedPath::position(double t) const {
  const auto [k, f] = locate(t);
  if (points_.size() < 2) return points_.front();
  return (1.0 - f) * points_[k] + f * points_[k + 1];
}

Eigen::Vector3d TimedPath::velocity(double t) const {
  if (points_.size() < 2 || t < 0.0 || t > horizon_) return Eigen::Vector3d::Zero();
  const auto [k, f] = locate(t);
  return (points_[k + 1] - points_[k]) / spacing_ * timing_.rate(t);
}

double TimedPath::yaw(double t) const {
  if (yaw_.size() < 2) {
    if (start_yaw_ == goal_yaw_) return goal_yaw_;
    return start_yaw_ + (goal_yaw_ - start_yaw_) * MinimumJerkPath::s(t / horizon_);
  }
  const auto [k, f] = locate(t);
  return (1.0 - f) * yaw_[k] + f * yaw_[k + 1];
}

double TimedPath::yawRate(double t) const {
  if (t < 0.0 || t > horizon_) return 0.0;
  if (yaw_.size() < 2) return (goal_yaw_ - start_yaw_) * MinimumJerkPath::sPrime(t / horizon_) / horizon_;
  const auto [k, f] = locate(t);
  return (yaw_[k + 1] - yaw_[k]) / spacing_ * timing_.rate(t);
}

Eigen::Vector3d TimedPath::pointAt(double sigma) const {
  if (points_.size() < 2) return points_.front();
  const auto [k, f] = locateAt(sigma);
  return (1.0 - f) * points_[k] + f * points_[k + 1];
}

double TimedPath::yawAt(double sigma) const {
  if (yaw_.size() < 2) return yaw_.front();
  const auto [k, f] = locateAt(sigma);
  return (1.0 - f) * yaw_[k] + f * yaw_[k + 1];
}

}  // namespace kleg
