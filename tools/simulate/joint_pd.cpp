#include "kleg/tools/simulate/joint_pd.h"

#include <algorithm>
#include <cmath>

#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation_plan.h"

namespace kleg::simulate {

JointPdGains jointPdGains(const SimulationPlan& plan, const SimulateOptions& options) {
  const double omega = 2.0 * M_PI * options.natural_frequency;
  JointPdGains gains;
  gains.inertia = plan.mass / static_cast<double>(plan.legs.size()) * plan.nominal_height * plan.nominal_height;
  gains.kp = omega * omega * gains.inertia;
  gains.kd = 2.0 * options.damping_ratio * omega * gains.inertia;
  return gains;
}

double jointTorque(const JointPdGains& gains, double tau_ff, double q_ref, double v_ref, double q, double v,
                   double effort, bool& saturated) {
  const double tau = tau_ff + gains.kp * (q_ref - q) + gains.kd * (v_ref - v);
  saturated = effort > 0.0 && std::fabs(tau) > effort;
  return saturated ? std::clamp(tau, -effort, effort) : tau;
}

}  // namespace kleg::simulate
