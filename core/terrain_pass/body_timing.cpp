#include "kleg/core/terrain_pass/body_timing.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "kleg/core/model/reference_path.h"

namespace kleg {

BodyTiming BodyTiming::minimumJerk(double length, double horizon) {
  BodyTiming timing;
  timing.length_ = length;
  timing.horizon_ = horizon;
  return timing;
}

BodyTiming BodyTiming::piecewise(std::vector<double> progress, std::vector<double> speed,
                                 std::vector<double> acceleration, double dt) {
  BodyTiming timing;
  timing.length_ = progress.back();
  timing.horizon_ = dt * static_cast<double>(acceleration.size());
  timing.dt_ = dt;
  timing.progress_ = std::move(progress);
  timing.speed_ = std::move(speed);
  timing.acceleration_ = std::move(acceleration);
  return timing;
}

std::pair<std::size_t, double> BodyTiming::interval(double t) const {
  const std::size_t last = acceleration_.size() - 1;
  const std::size_t i = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(t / dt_))), last);
  return {i, t - static_cast<double>(i) * dt_};
}

double BodyTiming::progress(double t) const {
  if (isMinimumJerk()) return length_ * MinimumJerkPath::s(std::clamp(t / horizon_, 0.0, 1.0));
  if (t <= 0.0) return 0.0;
  if (t >= horizon_) return length_;
  const auto [i, u] = interval(t);
  return std::clamp(progress_[i] + speed_[i] * u + 0.5 * acceleration_[i] * u * u, 0.0, length_);
}

double BodyTiming::rate(double t) const {
  if (t < 0.0 || t > horizon_) return 0.0;
  if (isMinimumJerk()) return length_ * MinimumJerkPath::sPrime(t / horizon_) / horizon_;
  const auto [i, u] = interval(t);
  return speed_[i] + acceleration_[i] * u;
}

double BodyTiming::largestAcceleration() const {
  double largest = 0.0;
  for (const double a : acceleration_) largest = std::max(largest, std::abs(a));
  return largest;
}

double BodyTiming::fastest() const {
  if (isMinimumJerk()) return horizon_ > 0.0 ? 15.0 * length_ / (8.0 * horizon_) : 0.0;
  double largest = 0.0;
  for (const double v : speed_) largest = std::max(largest, v);
  return largest;
}

}  // namespace kleg
