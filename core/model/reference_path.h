#pragma once
/// The reference the objective tracks and the initial guess starts from: a
/// CoM path c_ref(t) with heading ψ(t) over the horizon [0, T].

#include <Eigen/Core>

namespace kleg {

class ReferencePath {
 public:
  virtual ~ReferencePath() = default;
  virtual Eigen::Vector3d position(double t) const = 0;  ///< c_ref(t) [m]
  virtual Eigen::Vector3d velocity(double t) const = 0;  ///< ċ_ref(t) [m/s]
  virtual double yaw(double t) const = 0;                ///< ψ(t) [rad]
  virtual double yawRate(double t) const = 0;            ///< ψ̇(t) [rad/s], the derivative of yaw(t)
};

/// The straight line from start to goal with minimum-jerk timing,
/// c_ref(t) = c_start + (goal − start) s(t/T), s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,
/// so the reference starts and ends at rest. The heading turns with the same
/// timing, ψ(t) = ψ_start + (ψ_goal − ψ_start) s(t/T), so it too starts and
/// ends at rest (constant when the two are equal).
class MinimumJerkPath : public ReferencePath {
 public:
  MinimumJerkPath(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double horizon, double start_yaw,
                  double goal_yaw);
  Eigen::Vector3d position(double t) const override;
  Eigen::Vector3d velocity(double t) const override;
  double yaw(double t) const override;
  double yawRate(double t) const override;

  static double s(double tau);       ///< 10τ³ − 15τ⁴ + 6τ⁵
  static double sPrime(double tau);  ///< 30τ² − 60τ³ + 30τ⁴

 private:
  Eigen::Vector3d start_, goal_;
  double horizon_;
  double start_yaw_, goal_yaw_;
};

}  // namespace kleg
