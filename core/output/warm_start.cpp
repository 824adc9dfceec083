#include "kleg/core/output/warm_start.h"

#include <stdexcept>

#include "kleg/core/output/plan.h"

namespace kleg {

Eigen::VectorXd warmStartGuess(const PlanningProblem& relaxed, const Eigen::VectorXd& x,
                               const PlanningProblem& target) {
  const Layout& from = relaxed.layout;
  const Layout& to = target.layout;
  if (from.interval_count != to.interval_count || from.leg_count != to.leg_count ||
      from.foothold.size() != to.foothold.size() || x.size() != relaxed.problem.variableCount())
    throw std::invalid_argument("a warm start from a problem of another horizon, robot or contact schedule");
  Eigen::VectorXd guess = target.problem.initialGuess();
  for (int i = 0; i < to.knot_count; ++i) {
    guess.segment<3>(to.comIndex(i)) = x.segment<3>(from.comIndex(i));
    guess.segment<3>(to.linMomIndex(i)) = x.segment<3>(from.linMomIndex(i));
  }
  for (int i = 0; i < to.interval_count; ++i) {
    for (int leg = 0; leg < to.leg_count; ++leg) {
      const int force = to.forceIndex(i, leg);
      if (force < 0) continue;
      if (from.forceIndex(i, leg) < 0) throw std::invalid_argument("a warm start from another contact schedule");
      guess.segment<3>(force) = x.segment<3>(from.forceIndex(i, leg));
    }
  }
  for (std::size_t r = 0; r < to.foothold.size(); ++r)
    guess.segment<3>(to.foothold[r]) = x.segment<3>(from.foothold[r]);
  // Optimized swings: the relaxed plan's P where both have it; else the target's straight guess.
  for (int i = 0; i < to.knot_count; ++i)
    for (int leg = 0; leg < to.leg_count; ++leg)
      if (to.swingIndex(i, leg) >= 0 && from.swingIndex(i, leg) >= 0)
        guess.segment<3>(to.swingIndex(i, leg)) = x.segment<3>(from.swingIndex(i, leg));
  // The relaxed plan's durations too: its forces and states belong to its steps.
  if (to.hasDurations() && from.hasDurations())
    guess.segment(to.duration, static_cast<Eigen::Index>(to.spans.size())) =
        x.segment(from.duration, static_cast<Eigen::Index>(from.spans.size()));
  if (to.hasAngularMomentum()) {
    const std::vector<Eigen::Vector3d> k = integratedAngularMomentum(relaxed, x);
    for (int i = 0; i < to.knot_count; ++i) guess.segment<3>(to.angMomIndex(i)) = k[static_cast<std::size_t>(i)];
  }
  return guess;
}

Model warmStartModel(const Scenario& scenario) {
  return scenario.solver.warm_start == "drawn" ? scenario.model : Model::point_mass;
}

const char* warmStartSwing(const Scenario& scenario) {
  return scenario.solver.warm_start != "drawn" && scenario.robot.optimizesSwings() ? "optimized" : "drawn";
}

}  // namespace kleg
