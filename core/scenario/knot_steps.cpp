#include "kleg/core/scenario/knot_steps.h"

#include <cmath>

namespace kleg {

std::vector<double> knotSteps(const Scenario& s, const ContactSchedule& schedule, const Eigen::Matrix3d& Rt,
                              int axis) {
  const int N = schedule.intervalCount();
  const double dt = s.gait.dt, m = s.robot.mass;
  std::vector<double> steps(static_cast<std::size_t>(N), kInfinity);
  if (!s.robot.hasMaxNormalForce()) return steps;
  const double psi = s.task.yaw;
  const double per_foot = s.environment.friction * s.robot.max_normal_force * (std::abs(std::cos(psi)) + std::abs(std::sin(psi)));
  std::vector<double> impulse(static_cast<std::size_t>(N));  // the most |Δl^a| on interval i [N s]
  for (int i = 0; i < N; ++i) {
    double push = 0.0;
    for (const ExternalPush& p : s.environment.external_forces)
      if (p.actsAt((i + 0.5) * dt)) push += (Rt * p.force)[axis];
    impulse[static_cast<std::size_t>(i)] =
        dt * (static_cast<double>(schedule.legsInContact(i).size()) * per_foot + std::abs(push));
  }
  std::vector<double> to_end(static_cast<std::size_t>(N + 1), s.task.final_rest ? 0.0 : kInfinity);
  for (int i = N - 1; i >= 0; --i)
    to_end[static_cast<std::size_t>(i)] = to_end[static_cast<std::size_t>(i + 1)] + impulse[static_cast<std::size_t>(i)];
  double from_start = 0.0;  // l_0 = 0
  for (int i = 0; i < N; ++i) {
    steps[static_cast<std::size_t>(i)] = dt / m * std::min(from_start, to_end[static_cast<std::size_t>(i)]);
    from_start += impulse[static_cast<std::size_t>(i)];
  }
  return steps;
}

}  // namespace kleg
