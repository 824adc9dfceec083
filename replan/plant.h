#pragma once
/// The robot the closed loop drives: eqs (1)–(2) of docs/model.md (and the
/// base orientation for rigid_body) integrated with classic RK4, the contact
/// forces and footholds held over each step, and each force at the CoM
/// applied over its own time window: a step that a window's edge cuts is
/// split there, so that a push acts for exactly its duration wherever it
/// falls between the ticks.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// The centroidal state: c, l = m ċ, k and, for rigid_body, θ.
struct BodyState {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< c [m]
  Eigen::Vector3d lin_mom = Eigen::Vector3d::Zero();      ///< l [kg m/s]
  Eigen::Vector3d ang_mom = Eigen::Vector3d::Zero();      ///< k [kg m²/s]
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();  ///< θ = (roll, pitch, yaw) [rad]
};

/// What acts on the robot over a step: per leg, whether it is down, its
/// force and its foothold; and a force at the CoM.
struct PlantInput {
  std::vector<bool> contact;
  std::vector<Eigen::Vector3d> force;     ///< F_λ [N]
  std::vector<Eigen::Vector3d> foothold;  ///< S_λ [m]
  Eigen::Vector3d external = Eigen::Vector3d::Zero();  ///< F_e [N]
};

class Plant {
 public:
  /// `step` is the RK4 step [s]; the orientation is integrated for rigid_body only.
  Plant(const Scenario& scenario, double step = 1e-3);

  /// The state after `duration` seconds with `input` held.
  BodyState advance(const BodyState& state, const PlantInput& input, double duration) const;
  /// The state at `time` + `duration` from `state` at `time` [s], with
  /// `input` held and, on top of input.external, each of `forces` acting
  /// over [start, start + duration).
  BodyState advance(const BodyState& state, const PlantInput& input, double time, double duration,
                    const std::vector<ExternalPush>& forces) const;

 private:
  BodyState rate(const BodyState& state, const PlantInput& input) const;
  BodyState rk4(const BodyState& state, const PlantInput& input, double h) const;

  double mass_;
  Eigen::Vector3d gravity_;
  std::optional<Eigen::Matrix3d> inertia_;  ///< I_b, rigid_body only
  double step_;
};

}  // namespace kleg
