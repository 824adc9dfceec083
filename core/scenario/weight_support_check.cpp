#include "kleg/core/scenario/weight_support_check.h"

#include <cmath>
#include <cstdio>

#include "kleg/core/input/error.h"
#include "kleg/core/model/contact_schedule.h"

namespace kleg {

namespace {

/// The most vertical force a foot's f_max allows. On level ground F_z = F_n;
/// elsewhere the pyramid |F_t,j| ≤ μ F_n in a tilted frame gives at most
/// F_n √(1 + 2μ²) upwards (the frame's z components are a unit vector).
double mostVerticalForce(const Scenario& s) {
  const double f_max = s.robot.max_normal_force;
  if (s.environment.terrain->isLevel()) return f_max;
  const double mu = s.environment.friction;
  return f_max * std::sqrt(1.0 + 2.0 * mu * mu);
}

}  // namespace

VerticalImpulse verticalImpulse(const Scenario& s) {
  VerticalImpulse impulse;
  if (!s.task.final_rest || s.gait.optimizesDurations() || !s.robot.hasMaxNormalForce()) return impulse;
  const double dt = s.gait.dt;
  const int N = s.gait.intervalCount();
  const int first = static_cast<int>(std::lround(s.task.start_time / dt));
  const ContactSchedule schedule(phaseSpans(s.gait.phases, dt, s.robot.legCount()), s.robot.legCount(), N);
  const double weight = s.robot.mass * s.environment.gravity;
  for (int i = first; i < N; ++i) {
    const double t = (i + 0.5) * dt;
    double pushes = 0.0;
    for (const ExternalPush& push : s.environment.external_forces)
      if (push.actsAt(t)) pushes += push.force.z();
    impulse.needed += dt * (weight - pushes);
    impulse.foot_seconds += dt * static_cast<double>(schedule.legsInContact(i).size());
  }
  if (s.task.start_state.lin_mom) impulse.needed -= s.task.start_state.lin_mom->z();
  impulse.most = impulse.foot_seconds * mostVerticalForce(s);
  return impulse;
}

void checkWeightCanBeCarried(const Scenario& s) {
  const VerticalImpulse impulse = verticalImpulse(s);
  // A relative margin, so that rounding never refuses a gait that just suffices.
  if (!(impulse.most < impulse.needed * (1.0 - 1e-9)) || !s.source) return;
  const ConfigNode robot = (*s.source)["robot"];
  const bool written = robot.isMap() && robot.has("max_normal_force");
  const double suffices = impulse.needed / impulse.foot_seconds *
                          (s.robot.max_normal_force / mostVerticalForce(s));
  const auto n = [](double value) { return roundedText(value); };
  (written ? robot["max_normal_force"] : robot)
      .fail(n(s.robot.max_normal_force) + " N per foot" + (written ? "" : " (derived from the URDF)") +
            " carries at most " + n(impulse.most) + " N s over the plan, with feet down " + n(impulse.foot_seconds) +
            " s in all, but holding up " + n(s.robot.mass) + " kg for " + n(s.gait.duration() - s.task.start_time) +
            " s, to end at rest, needs " + n(impulse.needed) + " N s: raise it to at least " + n(suffices) +
            " N, or keep more feet down");
}

}  // namespace kleg
