#include "kleg/replan/plant.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "kleg/core/model/euler_rate_map.h"
#include "kleg/core/model/euler_rotation.h"

namespace kleg {
namespace {

BodyState plus(const BodyState& a, const BodyState& rate, double h) {
  return {a.com + h * rate.com, a.lin_mom + h * rate.lin_mom, a.ang_mom + h * rate.ang_mom,
          a.orientation + h * rate.orientation};
}

}  // namespace

Plant::Plant(const Scenario& scenario, double step)
    : mass_(scenario.robot.mass), gravity_(scenario.environment.gravityVector()), step_(step) {
  if (scenario.model == Model::rigid_body) inertia_ = scenario.robot.inertia;
}

BodyState Plant::rate(const BodyState& s, const PlantInput& input) const {
  BodyState d;
  d.com = s.lin_mom / mass_;                        // ċ = l/m
  d.lin_mom = mass_ * gravity_ + input.external;    // (1)
  for (std::size_t leg = 0; leg < input.contact.size(); ++leg) {
    if (!input.contact[leg]) continue;
    d.lin_mom += input.force[leg];
    d.ang_mom += (input.foothold[leg] - s.com).cross(input.force[leg]);  // (2)
  }
  if (inertia_) {
    // θ̇ = T(θ)⁻¹ ω with ω = R I_b⁻¹ Rᵀ k.
    const Eigen::Matrix3d R = EulerRotation::matrixOf(s.orientation);
    const Eigen::Vector3d omega = R * inertia_->inverse() * R.transpose() * s.ang_mom;
    d.orientation = EulerRateMap(s.orientation).matrix().partialPivLu().solve(omega);
  }
  return d;
}

BodyState Plant::rk4(const BodyState& state, const PlantInput& input, double h) const {
  BodyState s = state;
  const BodyState k1 = rate(s, input);
  const BodyState k2 = rate(plus(s, k1, h / 2), input);
  const BodyState k3 = rate(plus(s, k2, h / 2), input);
  const BodyState k4 = rate(plus(s, k3, h), input);
  s.com += h / 6 * (k1.com + 2 * k2.com + 2 * k3.com + k4.com);
  s.lin_mom += h / 6 * (k1.lin_mom + 2 * k2.lin_mom + 2 * k3.lin_mom + k4.lin_mom);
  s.ang_mom += h / 6 * (k1.ang_mom + 2 * k2.ang_mom + 2 * k3.ang_mom + k4.ang_mom);
  s.orientation += h / 6 * (k1.orientation + 2 * k2.orientation + 2 * k3.orientation + k4.orientation);
  return s;
}

BodyState Plant::advance(const BodyState& state, const PlantInput& input, double duration) const {
  return advance(state, input, 0.0, duration, {});
}

BodyState Plant::advance(const BodyState& state, const PlantInput& input, double time, double duration,
                         const std::vector<ExternalPush>& forces) const {
  const int steps = std::max(1, static_cast<int>(std::lround(duration / step_)));
  const double h = duration / steps;
  BodyState s = state;
  PlantInput held = input;
  std::vector<double> cuts;
  for (int n = 0; n < steps; ++n) {
    const double a = time + n * h, b = time + (n + 1) * h;
    // The step, cut where a force begins or ends inside it.
    cuts.assign({a, b});
    for (const ExternalPush& force : forces)
      for (double edge : {force.start, force.start + force.duration})
        if (edge > a && edge < b) cuts.push_back(edge);
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double middle = 0.5 * (cuts[c] + cuts[c + 1]);
      held.external = input.external;
      for (const ExternalPush& force : forces)
        if (force.actsAt(middle)) held.external += force.force;
      s = rk4(s, held, cuts[c + 1] - cuts[c]);
    }
  }
  return s;
}

}  // namespace kleg
