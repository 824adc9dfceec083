#include "kleg/core/model/phase.h"

#include <optional>

#include "kleg/core/blocks/body_reachability_constraint.h"
#include "kleg/core/blocks/centroidal_dynamics_constraint.h"
#include "kleg/core/blocks/friction_pyramid_constraint.h"
#include "kleg/core/blocks/reachability_constraint.h"
#include "kleg/core/blocks/tracking_costs.h"
#include "kleg/core/problem/problem_builder.h"

namespace kleg {

// The part of Phase that makes blocks, so it lives above core/blocks; the
// rest of Phase, which the blocks and the schedule use, is core/model/phase.cpp.

void Phase::contribute(const PhaseSpan& span, ProblemBuilder& builder) const {
  const Scenario& scenario = builder.scenario();
  const Layout& layout = builder.layout();
  const std::string& phase = std::to_string(span.index);
  const int n = span.intervalCount();

  // One force block per leg in contact, F = (0, 0, m g0 / |C|) to start.
  const double share = span.legs.empty() ? 0.0
                                         : scenario.robot.mass * scenario.environment.gravity /
                                               static_cast<double>(span.legs.size());
  // n·F ≤ f_max as a bound on F^z where the friction block says it is one.
  const double normal_limit =
      scenario.robot.hasMaxNormalForce() && FrictionPyramidConstraint::normalLimitIsBound(*scenario.environment.terrain)
          ? scenario.robot.max_normal_force
          : kInfinity;
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(3 * n, -kInfinity);
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(3 * n, kInfinity);
  for (int j = 0; j < n; ++j) upper[3 * j + 2] = normal_limit;
  for (int leg : span.legs) {
    Eigen::VectorXd initial = Eigen::VectorXd::Zero(3 * n);
    for (int j = 0; j < n; ++j) initial[3 * j + 2] = share;
    const int offset = builder.addVariables(
        "force " + scenario.robot.legs[static_cast<std::size_t>(leg)].name + " phase " + phase, initial, lower, upper, 3);
    for (int j = 0; j < n; ++j) builder.setForceIndex(span.first_interval + j, leg, offset + 3 * j);
  }

  builder.addConstraint(std::make_unique<CentroidalDynamicsConstraint>(
      layout, builder.reference(), scenario.robot.mass, scenario.environment.gravityVector(), span.first_interval,
      span.end_interval, span.legs));
  if (!span.legs.empty()) addContactBlocks(span, builder);
  addExtraBlocks(span, builder);
}

void Phase::addContactBlocks(const PhaseSpan& span, ProblemBuilder& builder) const {
  const Scenario& scenario = builder.scenario();
  const Layout& layout = builder.layout();
  const Robot& robot = scenario.robot;
  const std::optional<double> max_normal_force =
      robot.hasMaxNormalForce() ? std::optional<double>(robot.max_normal_force) : std::nullopt;
  builder.addConstraint(std::make_unique<FrictionPyramidConstraint>(
      layout, scenario.environment.friction, max_normal_force, scenario.environment.terrain, span.first_interval,
      span.end_interval, span.legs));
  // The box turns with the body where the orientation is a variable, else with the reference heading.
  if (layout.hasOrientation())
    builder.addConstraint(std::make_unique<BodyReachabilityConstraint>(layout, robot.legs, span.first_interval,
                                                                       span.end_interval, span.legs));
  else
    builder.addConstraint(std::make_unique<ReachabilityConstraint>(layout, builder.reference(), robot.legs,
                                                                    span.first_interval, span.end_interval, span.legs));

  builder.addCost(forceCost(layout, span, scenario.weights.F));
  builder.addCost(footholdCost(layout, builder.reference(), span, scenario.weights.S));
}

}  // namespace kleg
