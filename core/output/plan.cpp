#include "kleg/core/output/plan.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "kleg/core/model/euler_rate_map.h"
#include "kleg/core/model/euler_rotation.h"
#include "kleg/core/model/reference_path.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/terrain/swing_terrain.h"

namespace kleg {
namespace {

using Eigen::Vector3d;

/// Rounding of c + R q and back [m]: a drawn knot that far outside its box is inside.
constexpr double kBoxRounding = 1e-9;

/// The rotation of the reach box at knot i, as the model's reach rows rotate
/// it: R(θ_i) with a base orientation, else the reference heading R(ψ_i).
Eigen::Matrix3d boxRotation(const PlanningProblem& pp, const Plan& plan, int i) {
  const std::size_t k = static_cast<std::size_t>(i);
  return plan.orientation.empty() ? yawRotation(pp.reference.yaw[k]) : EulerRotation(plan.orientation[k]).matrix();
}

/// An air run of one leg between two of its contact runs: the intervals
/// first..last, lift-off at knot first and touch-down at knot last + 1.
struct Arc {
  int leg, first, last;
  std::size_t before, after;  ///< the contact runs (plan.footholds) it leaves and lands on
};

std::vector<Arc> arcsOf(const Layout& L) {
  std::vector<Arc> arcs;
  const ContactSchedule& schedule = *L.schedule;
  for (int leg = 0; leg < L.leg_count; ++leg)
    for (int i = 1; i < L.interval_count; ++i) {
      if (schedule.inContact(i, leg) || !schedule.inContact(i - 1, leg)) continue;
      int last = i;
      while (last + 1 < L.interval_count && !schedule.inContact(last + 1, leg)) ++last;
      if (last + 1 < L.interval_count)
        arcs.push_back({leg, i, last, static_cast<std::size_t>(schedule.runAt(i - 1, leg)),
                        static_cast<std::size_t>(schedule.runAt(last + 1, leg))});
      i = last;
    }
  return arcs;
}

/// Draws `arc` into plan.foot (docs/outputs.md, "Per interval"). At knot i
/// the foot is the mix (1 − w) W + w V, w = (4τ(1 − τ))², of the minimum-jerk
/// blend s(τ) in the world, W, and the same blend relative to the CoM in the
/// box's frame, V: at rest in the world at lift-off and touch-down, moving
/// with the body at mid-swing. Its place in the box's frame, q = R_iᵀ (p − c_i),
/// is clamped to the box r_λ ± b_λ; the foot then rises along z by the arc
/// 4τ(1 − τ)·swing_height above the higher of that point and the swing terrain
/// h̄, only as far as the box lets it, and never below h̄. h̄'s disc is half
/// the arc's largest knot-to-knot step (docs/model.md says what that buys the
/// straight lines between the drawn knots).
void drawArc(const PlanningProblem& pp, const Arc& arc, Plan& plan) {
  const Scenario& s = *pp.scenario;
  const Leg& leg = s.robot.legs[static_cast<std::size_t>(arc.leg)];
  const Vector3d lower = leg.nominal - leg.range, upper = leg.nominal + leg.range;
  const int a = arc.first, n = arc.last + 1 - arc.first;
  const auto com = [&](int k) -> const Vector3d& { return plan.com[static_cast<std::size_t>(a + k)]; };
  const auto time = [&](int k) { return plan.time[static_cast<std::size_t>(a + k)]; };
  const Vector3d& lift = plan.footholds[arc.before].position;
  const Vector3d& touch = plan.footholds[arc.after].position;
  const Vector3d q_lift = boxRotation(pp, plan, a).transpose() * (lift - com(0));
  const Vector3d q_touch = boxRotation(pp, plan, a + n).transpose() * (touch - com(n));

  std::vector<Vector3d> p(static_cast<std::size_t>(n + 1)), q(p.size());
  std::vector<Eigen::Matrix3d> R(p.size());
  std::vector<double> tau(p.size());
  p.front() = lift, p.back() = touch;
  Eigen::AlignedBox2d region(lift.head<2>());
  region.extend(touch.head<2>());
  double largest_step = 0.0;
  for (int k = 1; k <= n; ++k) {
    const std::size_t j = static_cast<std::size_t>(k);
    if (k < n) {
      tau[j] = (time(k) - time(0)) / (time(n) - time(0));
      R[j] = boxRotation(pp, plan, a + k);
      const double blend = MinimumJerkPath::s(tau[j]), body = std::pow(4.0 * tau[j] * (1.0 - tau[j]), 2);
      const Vector3d in_world = lift + blend * (touch - lift);
      const Vector3d in_body = com(k) + R[j] * (q_lift + blend * (q_touch - q_lift));
      q[j] = (R[j].transpose() * ((1.0 - body) * in_world + body * in_body - com(k))).cwiseMax(lower).cwiseMin(upper);
      p[j] = com(k) + R[j] * q[j];
      region.extend(p[j].head<2>());
    }
    largest_step = std::max(largest_step, (p[j] - p[j - 1]).head<2>().norm());
  }
  const Terrain& terrain = *s.environment.terrain;
  std::optional<SwingTerrain> swing;  // none for a diverged plan: then the terrain itself
  if (std::all_of(p.begin(), p.end(), [](const Vector3d& v) { return v.allFinite(); }))
    swing.emplace(terrain, swingDiscRadius(0.0, largest_step), region);
  for (int k = 1; k < n; ++k) {
    const std::size_t j = static_cast<std::size_t>(k);
    Vector3d& foot = p[j];
    const double ground = swing ? swing->height(foot.x(), foot.y()) : terrain.height(foot.x(), foot.y());
    const double wanted = std::max(foot.z(), ground) + 4.0 * tau[j] * (1.0 - tau[j]) * s.robot.swing_height;
    // Moving the foot by d along world z moves q by d·R_iᵀ e_z: the d that keep q in the box.
    const Vector3d up = R[j].row(2).transpose();
    double down_to = -kInfinity, up_to = kInfinity;
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(up[axis]) < 1e-12) continue;
      const double d0 = (lower[axis] - q[j][axis]) / up[axis], d1 = (upper[axis] - q[j][axis]) / up[axis];
      down_to = std::max(down_to, std::min(d0, d1));
      up_to = std::min(up_to, std::max(d0, d1));
    }
    const double shift = wanted - foot.z();
    foot.z() = std::max(ground, foot.z() + (up_to >= down_to ? std::clamp(shift, down_to, up_to) : shift));
  }
  for (int k = 0; k < n; ++k)
    plan.foot[static_cast<std::size_t>(a + k)][static_cast<std::size_t>(arc.leg)] = p[static_cast<std::size_t>(k)];
}

}  // namespace

Plan extractPlan(const PlanningProblem& pp, const Eigen::VectorXd& x) {
  const Layout& L = pp.layout;
  const Scenario& s = *pp.scenario;
  const int N = L.interval_count, K = L.leg_count;
  Plan plan;
  for (int i = 0; i < N; ++i) plan.step.push_back(L.step(i).at(x.data()));
  if (L.hasDurations())
    for (std::size_t p = 0; p < L.spans.size(); ++p) {
      plan.written_durations.push_back(s.gait.phases[static_cast<std::size_t>(L.spans[p].index)]->duration());
      plan.durations.push_back(x[L.duration + static_cast<int>(p)]);
    }
  plan.time = L.knotTimes(x.data());
  for (int i = 0; i <= N; ++i) {
    plan.com.push_back(x.segment<3>(L.comIndex(i)));
    plan.lin_mom.push_back(x.segment<3>(L.linMomIndex(i)));
    if (L.hasAngularMomentum()) plan.ang_mom.push_back(x.segment<3>(L.angMomIndex(i)));
    if (L.hasOrientation()) plan.orientation.push_back(x.segment<3>(L.orientationIndex(i)));
  }
  if (!L.hasAngularMomentum()) plan.ang_mom = integratedAngularMomentum(pp, x);
  const auto& runs = L.schedule->runs();
  for (std::size_t r = 0; r < runs.size(); ++r)
    plan.footholds.push_back({runs[r].leg, runs[r].first, runs[r].last, x.segment<3>(L.foothold[r]),
                              pp.reference.footholds[r]});

  plan.contact.assign(static_cast<std::size_t>(N), std::vector<bool>(static_cast<std::size_t>(K), false));
  plan.force.assign(static_cast<std::size_t>(N), std::vector<Vector3d>(static_cast<std::size_t>(K), Vector3d::Zero()));
  plan.foot = plan.force;
  for (int leg = 0; leg < K; ++leg) {
    // The runs of this leg in time order; `next` walks along them with i, so
    // lift-off and touch-down are found in one pass.
    std::vector<std::size_t> own;
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (runs[r].leg == leg) own.push_back(r);
    std::sort(own.begin(), own.end(), [&](std::size_t a, std::size_t b) { return runs[a].first < runs[b].first; });
    std::size_t next = 0;  // the first run of this leg that ends at or after i
    for (int i = 0; i < N; ++i) {
      while (next < own.size() && runs[own[next]].last < i) ++next;
      auto& foot = plan.foot[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)];
      const int run = L.schedule->runAt(i, leg);
      if (run >= 0) {
        plan.contact[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)] = true;
        plan.force[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)] = x.segment<3>(L.forceIndex(i, leg));
        foot = x.segment<3>(L.foothold[static_cast<std::size_t>(run)]);
        continue;
      }
      const PlannedFoothold* before = next > 0 ? &plan.footholds[own[next - 1]] : nullptr;
      const PlannedFoothold* after = next < own.size() ? &plan.footholds[own[next]] : nullptr;
      if (before && after) continue;  // an arc, drawn below
      if (before || after) {
        foot = (before ? before : after)->position;
      } else {
        // A leg that never touches down hangs at its nominal place relative to the CoM.
        foot = plan.com[static_cast<std::size_t>(i)] +
               boxRotation(pp, plan, i) * s.robot.legs[static_cast<std::size_t>(leg)].nominal;
      }
    }
  }
  for (const Arc& arc : arcsOf(L)) drawArc(pp, arc, plan);
  // Optimized swings are where the solve put them, not where an arc is drawn.
  for (int i = 0; i < N; ++i)
    for (int leg = 0; leg < K; ++leg)
      if (L.swingIndex(i, leg) >= 0)
        plan.foot[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)] = x.segment<3>(L.swingIndex(i, leg));
  // Knot N: P_N where it is a variable (a free last end), else where the last interval left the foot.
  for (int leg = 0; leg < K; ++leg) {
    const std::size_t l = static_cast<std::size_t>(leg);
    if (L.swingIndex(N, leg) >= 0) plan.final_foot.push_back(x.segment<3>(L.swingIndex(N, leg)));
    else if (std::any_of(runs.begin(), runs.end(), [&](const ContactRun& run) { return run.leg == leg; }))
      plan.final_foot.push_back(plan.foot.back()[l]);
    else
      plan.final_foot.push_back(plan.com.back() + boxRotation(pp, plan, N) * s.robot.legs[l].nominal);
  }
  plan.external_force = pp.reference.external_force;
  plan.objective = pp.problem.objective(x.data());
  plan.objective_terms = pp.problem.objectiveTerms(x.data());
  for (const char* term : {"lin_mom", "ang_mom", "force", "foothold"}) plan.objective_terms.emplace(term, 0.0);
  return plan;
}

const Vector3d& footAtKnot(const Plan& plan, std::size_t knot, std::size_t leg) {
  return knot < plan.foot.size() ? plan.foot[knot][leg] : plan.final_foot[leg];
}

bool inAirAtKnot(const Plan& plan, std::size_t knot, std::size_t leg) {
  return !plan.contact[std::min(knot, plan.contact.size() - 1)][leg];
}

std::vector<std::vector<std::optional<Vector3d>>> swingFeet(const Plan& plan) {
  std::vector<std::vector<std::optional<Vector3d>>> swing(plan.time.size());
  for (std::size_t i = 0; i < swing.size(); ++i)
    for (std::size_t leg = 0; leg < plan.final_foot.size(); ++leg)
      swing[i].push_back(inAirAtKnot(plan, i, leg) ? std::optional<Vector3d>(footAtKnot(plan, i, leg)) : std::nullopt);
  return swing;
}

namespace {

/// max over the axes of |q − r_λ| − b_λ, q the foot of `leg` at knot i in its box's frame [m].
double beyondBox(const PlanningProblem& pp, const Plan& plan, int i, int leg) {
  const Leg& l = pp.scenario->robot.legs[static_cast<std::size_t>(leg)];
  const std::size_t k = static_cast<std::size_t>(i);
  const Vector3d q = boxRotation(pp, plan, i).transpose() * (footAtKnot(plan, k, static_cast<std::size_t>(leg)) - plan.com[k]);
  return ((q - l.nominal).cwiseAbs() - l.range).maxCoeff();
}

/// Calls visit(knot, leg) for each knot where a swing foot is in the air
/// away from its footholds: inside each drawn arc, or where P is a variable.
template <typename Visit>
void forEachSwingKnot(const PlanningProblem& pp, Visit visit) {
  const Layout& L = pp.layout;
  if (L.swing.empty()) {
    for (const Arc& arc : arcsOf(L))
      for (int i = arc.first + 1; i <= arc.last; ++i) visit(i, arc.leg);
    return;
  }
  for (int i = 0; i < L.knot_count; ++i)
    for (int leg = 0; leg < L.leg_count; ++leg)
      if (L.swingIndex(i, leg) >= 0) visit(i, leg);
}

}  // namespace

SwingExcursion worstSwingExcursion(const PlanningProblem& pp, const Plan& plan) {
  SwingExcursion worst;
  if (!pp.layout.swing.empty()) return worst;  // optimized: the arcs' knots are P, in their boxes by the reach rows
  worst.distance = kBoxRounding;
  for (const Arc& arc : arcsOf(pp.layout))
    for (int i = arc.first + 1; i <= arc.last; ++i)
      if (const double beyond = beyondBox(pp, plan, i, arc.leg); beyond > worst.distance)
        worst = {beyond, arc.leg, plan.time[static_cast<std::size_t>(i)]};
  if (worst.leg < 0) worst.distance = 0.0;
  return worst;
}

SwingCheck checkSwings(const PlanningProblem& pp, const Plan& plan) {
  SwingCheck check;
  const Terrain& terrain = *pp.scenario->environment.terrain;
  forEachSwingKnot(pp, [&](int i, int leg) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Vector3d& p = footAtKnot(plan, k, static_cast<std::size_t>(leg));
    const double beyond = beyondBox(pp, plan, i, leg), above = p.z() - terrain.height(p.x(), p.y());
    // The first knot sets both; a NaN (a diverged plan) is kept once it is seen.
    if (check.knots++ == 0 || beyond > check.reach.value || std::isnan(beyond)) check.reach = {beyond, leg, plan.time[k]};
    if (check.knots == 1 || above < check.clearance.value || std::isnan(above))
      check.clearance = {above, leg, plan.time[k]};
  });
  return check;
}

std::string swingCheckLine(const PlanningProblem& pp, const SwingCheck& check) {
  if (check.knots == 0) return "";
  const auto& legs = pp.scenario->robot.legs;
  const auto where = [&](const SwingExtreme& e) {
    char text[64];
    std::snprintf(text, sizeof text, " (%s, t = %.3f s)", legs[static_cast<std::size_t>(e.leg)].name.c_str(), e.time);
    return std::string(text);
  };
  // Said the way round a reader checks it: inside by how much, or beyond (a
  // NaN of a diverged plan as outside). To the nanometre: an arc clamped to
  // its box lies on the edge, not 1e-16 m beyond.
  const double beyond = std::round(check.reach.value * 1e9) / 1e9;
  char reach[80], clearance[80];
  if (!(beyond <= 0.0))
    std::snprintf(reach, sizeof reach, "up to %.3g m beyond the reach box", beyond);
  else
    std::snprintf(reach, sizeof reach, "inside the reach box by at least %.3g m", -beyond + 0.0);
  if (check.clearance.value >= 0.0)
    std::snprintf(clearance, sizeof clearance, "at least %.3g m above the terrain", check.clearance.value);
  else
    std::snprintf(clearance, sizeof clearance, "down to %.3g m below the terrain", std::abs(check.clearance.value));
  return std::string("swing feet (") + (pp.layout.swing.empty() ? "drawn" : "optimized") + "), " +
         std::to_string(check.knots) + " knots: " + reach + where(check.reach) + ", " + clearance +
         where(check.clearance) + "\n";
}

std::vector<Vector3d> integratedAngularMomentum(const PlanningProblem& pp, const Eigen::VectorXd& x) {
  const Layout& L = pp.layout;
  std::vector<Vector3d> k{Vector3d::Zero()};
  for (int i = 0; i < L.interval_count; ++i) {
    const Vector3d c = x.segment<3>(L.comIndex(i));
    Vector3d torque = Vector3d::Zero();
    for (int leg = 0; leg < L.leg_count; ++leg) {
      if (!L.schedule->inContact(i, leg)) continue;
      const ContactIndex at = L.contactIndex(i, leg);
      torque += (x.segment<3>(at.foothold) - c).cross(x.segment<3>(at.force));
    }
    k.push_back(k.back() + L.step(i).at(x.data()) * torque);
  }
  return k;
}

double resimulationError(const PlanningProblem& pp, const Plan& plan) {
  const Scenario& s = *pp.scenario;
  const double m = s.robot.mass;
  const Vector3d gravity = s.environment.gravityVector();
  Vector3d c = plan.com.front(), l = plan.lin_mom.front(), k = plan.ang_mom.front();
  const bool turning = !plan.orientation.empty();
  Eigen::Matrix3d inverse_inertia = Eigen::Matrix3d::Identity();
  if (turning) inverse_inertia = s.robot.inertia->inverse();
  Vector3d theta = turning ? plan.orientation.front() : Vector3d::Zero();
  double worst = 0.0;
  for (int i = 0; i < pp.layout.interval_count; ++i) {
    const double dt = plan.step[static_cast<std::size_t>(i)];  // the solved step of the interval
    Vector3d force = m * gravity + plan.external_force[static_cast<std::size_t>(i)];
    Vector3d torque = Vector3d::Zero();
    for (int leg = 0; leg < pp.layout.leg_count; ++leg) {
      if (!plan.contact[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)]) continue;
      const Vector3d& F = plan.force[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)];
      const Vector3d& S = plan.foot[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)];
      force += F;
      torque += (S - c).cross(F);
    }
    const Vector3d c_next = c + dt / m * l;
    const Vector3d l_next = l + dt * force;
    const Vector3d k_next = k + dt * torque;
    const std::size_t n = static_cast<std::size_t>(i + 1);
    if (turning) {
      // (8): θ_{i+1} = θ_i + Δt T(θ_i)⁻¹ R(θ_i) I_b⁻¹ R(θ_i)ᵀ k_i.
      const Eigen::Matrix3d R = EulerRotation(theta).matrix();
      theta += dt * EulerRateMap(theta).matrix().lu().solve(R * inverse_inertia * R.transpose() * k);
      worst = std::max(worst, (theta - plan.orientation[n]).cwiseAbs().maxCoeff());
    }
    c = c_next, l = l_next, k = k_next;
    worst = std::max({worst, (c - plan.com[n]).cwiseAbs().maxCoeff(), (l - plan.lin_mom[n]).cwiseAbs().maxCoeff(),
                      (k - plan.ang_mom[n]).cwiseAbs().maxCoeff()});
  }
  return worst;
}

}  // namespace kleg
