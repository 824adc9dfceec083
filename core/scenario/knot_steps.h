#pragma once
/// The momentum part of the kinematic relaxation the pre-checks share
/// (reach_check.h, gap_check.h): on level ground |F^a| ≤ μ f_max (|cos ψ| +
/// |sin ψ|) per foot, so |l_i^a| is at most the impulse summed from the start
/// (l_0 = 0) or to the end (l_N = 0 with task.final.rest), and the CoM moves
/// |c_{i+1}^a − c_i^a| = Δt |l_i^a| / m at most on interval i.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// The most |c_{i+1}^a − c_i^a| can be on each interval i along `axis` of the
/// frame Rt turns into, from the momentum the force limit allows (infinite
/// without one) [m].
std::vector<double> knotSteps(const Scenario& s, const ContactSchedule& schedule, const Eigen::Matrix3d& Rt, int axis);

}  // namespace kleg
