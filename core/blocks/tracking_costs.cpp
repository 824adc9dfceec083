#include "kleg/core/blocks/tracking_costs.h"

namespace kleg {
namespace {

/// ½ w Σ_i ‖x_i − target_i‖² over every knot, x_i at first + 3i.
QuadraticCost knotTracking(std::string name, CostTerm term, double weight, const Layout& layout, int first,
                           const std::vector<Eigen::Vector3d>& targets) {
  QuadraticCost cost{std::move(name), term, weight, {}, {}};
  for (int i = 0; i < layout.knot_count; ++i)
    cost.addTracking(first + 3 * i, targets[static_cast<std::size_t>(i)].data(), 3);
  return cost;
}

}  // namespace

QuadraticCost linearMomentumCost(const Layout& layout, const KnotReference& reference) {
  return knotTracking("linear momentum tracking", CostTerm::kLinearMomentum, 1.0, layout, layout.lin_mom,
                      reference.lin_mom);
}

QuadraticCost angularMomentumCost(const Layout& layout, const KnotReference& reference, double weight) {
  return knotTracking("angular momentum tracking", CostTerm::kAngularMomentum, weight, layout, layout.ang_mom,
                      reference.ang_mom);
}

QuadraticCost orientationCost(const Layout& layout, const KnotReference& reference, double weight) {
  std::vector<Eigen::Vector3d> targets;
  for (double yaw : reference.yaw) targets.emplace_back(0.0, 0.0, yaw);
  return knotTracking("orientation tracking", CostTerm::kOrientation, weight, layout, layout.orientation, targets);
}

QuadraticCost forceCost(const Layout& layout, const PhaseSpan& span, double weight) {
  QuadraticCost cost{"force phase " + std::to_string(span.index), CostTerm::kForce, weight, {}, {}};
  const double zero[3] = {0.0, 0.0, 0.0};
  for (int i = span.first_interval; i < span.end_interval; ++i)
    for (int leg : span.legs) cost.addTracking(layout.forceIndex(i, leg), zero, 3);
  return cost;
}

QuadraticCost footholdCost(const Layout& layout, const KnotReference& reference, const PhaseSpan& span,
                           double weight) {
  QuadraticCost cost{"foothold phase " + std::to_string(span.index), CostTerm::kFoothold, weight, {}, {}};
  for (int i = span.first_interval; i < span.end_interval; ++i) {
    for (int leg : span.legs) {
      const int run = layout.schedule->runAt(i, leg);
      cost.addTracking(layout.footholdIndex(i, leg), reference.footholds[static_cast<std::size_t>(run)].data(), 3);
    }
  }
  return cost;
}

}  // namespace kleg
