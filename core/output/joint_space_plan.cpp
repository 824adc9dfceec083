#include "kleg/core/output/joint_space_plan.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace kleg {
namespace {

/// |value| / limit at its largest over `rows` (row r at knot r), for the
/// joints that have the limit.
JointLimitCheck worstUsage(const std::vector<Eigen::VectorXd>& rows, const Eigen::VectorXd& limit) {
  JointLimitCheck worst;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (Eigen::Index j = 0; j < limit.size(); ++j) {
      if (!(limit[j] > 0.0)) continue;  // NaN: no limit
      const double usage = std::abs(rows[i][j]) / limit[j];
      if (worst.joint >= 0 && usage <= worst.usage) continue;
      worst = {static_cast<int>(j), static_cast<int>(i), rows[i][j], limit[j], usage, usage > 1.0};
    }
  return worst;
}

/// The largest distance past a position bound (negative: the least margin
/// inside), and the bound.
JointLimitCheck worstPosition(const JointSpacePlan& plan) {
  JointLimitCheck worst;
  for (std::size_t i = 0; i < plan.q.size(); ++i)
    for (Eigen::Index j = 0; j < plan.lower.size(); ++j) {
      if (std::isnan(plan.lower[j]) || std::isnan(plan.upper[j])) continue;
      const double q = plan.q[i][j];
      const double below = plan.lower[j] - q, above = q - plan.upper[j];
      const double past = std::max(below, above);
      if (worst.joint >= 0 && past <= worst.usage) continue;
      worst = {static_cast<int>(j), static_cast<int>(i), q, below > above ? plan.lower[j] : plan.upper[j], past,
               past > 0.0};
    }
  return worst;
}

std::string jointName(const JointSpacePlan& plan, int joint) {
  const int leg = plan.leg[static_cast<std::size_t>(joint)];
  return plan.names[static_cast<std::size_t>(joint)] +
         (leg >= 0 ? " (leg " + plan.legs[static_cast<std::size_t>(leg)] + ")" : "");
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char line[160];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

/// "FR_calf_joint (leg FR) torque 31.2 N m > effort 23.7 N m at t = 1.320 s"
std::string limitLine(const JointSpacePlan& plan, const JointLimitCheck& check, const char* what, const char* limit_name) {
  const bool prismatic = plan.prismatic[static_cast<std::size_t>(check.joint)];
  const std::string unit = std::string(what) == "torque"     ? (prismatic ? "N" : "N m")
                           : std::string(what) == "velocity" ? (prismatic ? "m/s" : "rad/s")
                                                             : (prismatic ? "m" : "rad");
  std::string relation = check.exceeded ? ">" : "<=", bound = limit_name;
  double value = std::abs(check.value);
  if (std::string(what) == "position") {
    const bool upper = check.limit == plan.upper[check.joint];
    relation = upper ? relation : (check.exceeded ? "<" : ">=");
    bound = upper ? "upper bound" : "lower bound";
    value = check.value;
  }
  return jointName(plan, check.joint) + " " + what + format(" %.4g ", value) + unit + " " + relation + " " + bound +
         format(" %.4g ", check.limit) + unit + format(" at t = %.3f s", plan.time[static_cast<std::size_t>(check.knot)]);
}

struct NamedCheck {
  const JointLimitCheck* check;
  const char* what;
  const char* limit_name;
};

std::vector<NamedCheck> limitChecks(const JointSpaceChecks& checks) {
  return {{&checks.position, "position", ""},
          {&checks.velocity, "velocity", "limit"},
          {&checks.torque, "torque", "effort"}};
}

}  // namespace

JointSpaceChecks checkJointSpace(const JointSpacePlan& plan) {
  JointSpaceChecks checks;
  checks.position = worstPosition(plan);
  checks.velocity = worstUsage(plan.dq, plan.velocity);
  checks.torque = worstUsage(plan.tau, plan.effort);
  for (std::size_t i = 0; i < plan.ik_residual.size(); ++i) {
    if (plan.ik_residual[i] <= checks.ik_residual) continue;
    checks.ik_residual = plan.ik_residual[i];
    checks.ik_knot = static_cast<int>(i);
    checks.ik_leg = -1;
    for (std::size_t leg = 0; leg < plan.ik_leg_residual[i].size(); ++leg)
      if (plan.ik_leg_residual[i][leg] == plan.ik_residual[i]) checks.ik_leg = static_cast<int>(leg);
  }
  for (const Vector6d& w : plan.base_wrench_residual) {
    checks.base_force = std::max(checks.base_force, w.head<3>().norm());
    checks.base_moment = std::max(checks.base_moment, w.tail<3>().norm());
  }
  for (std::size_t i = 0; i < plan.momentum_mismatch.size(); ++i)
    if (plan.momentum_mismatch[i] > checks.momentum_mismatch) {
      checks.momentum_mismatch = plan.momentum_mismatch[i];
      checks.momentum_knot = static_cast<int>(i);
    }
  return checks;
}

std::vector<std::string> jointSpaceWarnings(const JointSpacePlan& plan, const JointSpaceChecks& checks) {
  std::vector<std::string> lines;
  for (const NamedCheck& named : limitChecks(checks))
    if (named.check->exceeded) lines.push_back(limitLine(plan, *named.check, named.what, named.limit_name));
  if (checks.ik_residual > plan.ik_tolerance)
    lines.push_back(std::string("inverse kinematics short by ") + format("%.3g m", checks.ik_residual) + " (" +
                    (checks.ik_leg >= 0 ? "leg " + plan.legs[static_cast<std::size_t>(checks.ik_leg)] : std::string("CoM")) +
                    format(") at t = %.3f s: the plan leaves the robot's reach",
                           plan.time[static_cast<std::size_t>(checks.ik_knot)]));
  return lines;
}

std::string jointSpaceSummary(const JointSpacePlan& plan, const JointSpaceChecks& checks) {
  std::ostringstream out;
  out << "joint space: " << plan.names.size() << " joints, " << plan.q.size() << " knots\n";
  for (const NamedCheck& named : limitChecks(checks))
    out << "  " << named.what << ": "
        << (named.check->joint >= 0 ? "worst " + limitLine(plan, *named.check, named.what, named.limit_name)
                                    : std::string("no joint has a limit"))
        << "\n";
  out << format("  inverse kinematics residual %.3e m (tolerance %.0e m)", checks.ik_residual, plan.ik_tolerance)
      << format(" worst at t = %.3f s\n", plan.time.empty() ? 0.0 : plan.time[static_cast<std::size_t>(checks.ik_knot)]);
  out << format("  base wrench residual (the legs' own dynamics): max force %.4g N, max moment %.4g N m\n",
                checks.base_force, checks.base_moment);
  out << format("  centroidal momentum mismatch %.4g at t = %.3f s\n", checks.momentum_mismatch,
                plan.time.empty() ? 0.0 : plan.time[static_cast<std::size_t>(checks.momentum_knot)]);
  for (const std::string& line : jointSpaceWarnings(plan, checks)) out << "  exceeded: " << line << "\n";
  return out.str();
}

}  // namespace kleg
