#pragma once
/// A body path through planar waypoints, timed over the horizon so that it
/// starts and ends at rest: the arc length travelled at t is σ(t) of its
/// BodyTiming, by default
///   σ(t) = L s(t/T),  s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,
/// the minimum-jerk profile of the straight-line reference applied to the
/// length L of the path (the terrain pass may choose another, timing_search.h).
/// The path is resampled at equal arc length; between
/// samples it is linear, so ċ_ref(t) = (P_{k+1} − P_k)/Δσ · σ̇(t).
/// The heading follows the tangent, ψ = atan2 of the chord over ± kHeadingWindow
/// of arc length (one-sided at the ends, so it is constant there), unwrapped
/// so that it never jumps by 2π, turned by the task's headings: a body asked
/// to start at ψ_start and end at ψ_goal while the walk runs along ψ_walk
/// (the direction from the first waypoint to the last) is turned from the
/// tangent by δ_start = ψ_start − ψ_walk at the start and δ_goal = ψ_goal − ψ_walk
/// at the goal, blended along the path as
///   ψ_k = ψ_tan,k + δ_start (1 − s(σ_k/L)) + δ_goal s(σ_k/L).
/// A path that leaves and reaches its ends along the walk so starts at ψ_start
/// and ends at ψ_goal; one that leaves sideways round an obstacle starts as
/// much off ψ_start as its tangent is off the walk. (ψ_walk is taken on the
/// branch nearest each end's tangent, so δ is the turn the task asks, never
/// a whole turn more.) The turn is a function of arc length, so the poses the
/// traversability check sees are the poses the reference holds. A path that is
/// a point turns in place with the minimum-jerk timing,
///   ψ(t) = ψ_start + (ψ_goal − ψ_start) s(t/T).
/// The CoM height is given per sample by the
/// caller and smoothed along the path over ± kHeightWindow.

#include <Eigen/Core>
#include <functional>
#include <utility>
#include <vector>

#include "kleg/core/model/reference_path.h"
#include "kleg/core/terrain_pass/body_timing.h"

namespace kleg {

/// Arc length between samples of the path, at most [m].
constexpr double kPathSampleSpacing = 0.01;
/// Half the chord over which the heading is taken [m]: it averages the
/// direction over about a foot's reach, so corners left by the planner turn
/// the body gradually.
constexpr double kHeadingWindow = 0.3;
/// Half the window of the moving average of the CoM height [m]: the ground
/// under the feet changes in steps as each foot crosses an edge, the body
/// height should not.
constexpr double kHeightWindow = 0.15;
/// A path shorter than this is a point: the body stays where it is [m].
constexpr double kPointPathLength = 1e-3;

class TimedPath : public ReferencePath {
 public:
  /// `height(x, y, ψ)` is the CoM height wanted at a pose [m]; the body
  /// heads ψ_start = `start_yaw` at the start and ψ_goal = `goal_yaw` at the goal.
  TimedPath(const std::vector<Eigen::Vector2d>& waypoints, double horizon, double start_yaw, double goal_yaw,
            const std::function<double(double, double, double)>& height);
  /// The same path with another timing over it (of the same length and horizon).
  TimedPath(const TimedPath& path, BodyTiming timing);

  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;
  double yaw(double t) const override;
  /// The derivative of yaw(t): (ψ_{k+1} − ψ_k)/Δσ · σ̇(t) along the path.
  double yawRate(double t) const override;

  double length() const { return length_; }  ///< L [m]
  const BodyTiming& timing() const { return timing_; }
  /// The point and the heading at arc length σ, as position() and yaw() give them when σ(t) = σ.
  Eigen::Vector3d pointAt(double sigma) const;
  double yawAt(double sigma) const;

 private:
  /// The sample index k and the fraction within [σ_k, σ_{k+1}] at time t.
  std::pair<std::size_t, double> locate(double t) const;
  /// The same at arc length σ.
  std::pair<std::size_t, double> locateAt(double sigma) const;

  double horizon_;
  double length_ = 0.0;
  double spacing_ = 0.0;                 ///< Δσ [m]
  std::vector<Eigen::Vector3d> points_;  ///< P_k = (x, y, z) at σ_k = kΔσ
  std::vector<double> yaw_;              ///< ψ_k
  double start_yaw_, goal_yaw_;          ///< ψ_start, ψ_goal: the turn in place of a point path
  BodyTiming timing_;                    ///< σ(t)
};

}  // namespace kleg
