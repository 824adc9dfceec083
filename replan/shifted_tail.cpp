#include "kleg/replan/shifted_tail.h"

namespace kleg {

void rollOutShiftedTail(const Scenario& plan, const Plant& model, const PlanningProblem& next, int first,
                        const std::vector<int>& from, Eigen::VectorXd& x) {
  const Layout& L = next.layout;
  const auto mapped = [&from](int index) { return from[static_cast<std::size_t>(index)] >= 0; };
  int knot = L.knot_count - 1;  // the last knot the shift places
  while (knot > 0 && !mapped(L.comIndex(knot))) --knot;
  if (knot == L.knot_count - 1) return;

  const double dt = plan.gait.dt;
  const auto l = [](int leg) { return static_cast<std::size_t>(leg); };
  BodyState state;
  PlantInput input;
  input.contact.assign(l(L.leg_count), false);
  input.force.assign(l(L.leg_count), Eigen::Vector3d::Zero());
  input.foothold.assign(l(L.leg_count), Eigen::Vector3d::Zero());
  state.com = x.segment<3>(L.comIndex(knot));
  state.lin_mom = x.segment<3>(L.linMomIndex(knot));
  if (L.hasAngularMomentum()) state.ang_mom = x.segment<3>(L.angMomIndex(knot));
  if (L.hasOrientation()) state.orientation = x.segment<3>(L.orientationIndex(knot));
  for (; knot < L.interval_count; ++knot) {
    for (int leg = 0; leg < L.leg_count; ++leg) {
      input.contact[l(leg)] = L.schedule->inContact(knot, leg);
      if (!input.contact[l(leg)]) continue;
      input.force[l(leg)] = x.segment<3>(L.forceIndex(knot, leg));
      input.foothold[l(leg)] = x.segment<3>(L.footholdIndex(knot, leg));
    }
    // F_e,i at the interval's midpoint, as assembly takes it.
    input.external.setZero();
    for (const ExternalPush& push : plan.environment.external_forces)
      if (push.actsAt((first + knot + 0.5) * dt)) input.external += push.force;
    const BodyState rate = model.rate(state, input);
    state.com += dt * rate.com;
    state.lin_mom += dt * rate.lin_mom;
    x.segment<3>(L.comIndex(knot + 1)) = state.com;
    x.segment<3>(L.linMomIndex(knot + 1)) = state.lin_mom;
    if (L.hasAngularMomentum()) {
      state.ang_mom += dt * rate.ang_mom;
      x.segment<3>(L.angMomIndex(knot + 1)) = state.ang_mom;
    }
    if (L.hasOrientation()) {
      state.orientation += dt * rate.orientation;
      x.segment<3>(L.orientationIndex(knot + 1)) = state.orientation;
    }
  }
}

}  // namespace kleg
