#include "kleg/core/output/plan.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "kleg/core/model/euler_rate_map.h"
#include "kleg/core/model/euler_rotation.h"

namespace kleg {
namespace {

using Eigen::Vector3d;

/// Minimum-jerk blend 0 → 1, zero velocity and acceleration at both ends.
double blend(double tau) { return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau); }

/// Spacing of the terrain samples under a swing foot's step between two output samples [m].
constexpr double kSwingGroundSpacing = 0.005;
/// At most this many spacings per step (1 m): a longer step (an unconverged
/// plan far from home) is sampled more coarsely, so the output work is bounded
/// by the problem size and never by a distance.
constexpr double kSwingGroundSamples = 200;

/// The swing foot from `from` (lift-off) to `to` (touch-down) at τ ∈ (0, 1),
/// with output samples dτ apart: horizontally a minimum-jerk blend p(τ);
/// vertically the higher of the straight blend and the highest ground under
/// the foot between p(τ − dτ) and p(τ + dτ), plus a clearance bump 4τ(1−τ)·h.
/// Each sample then lies above all ground under the segments to its
/// neighbours, so the straight line between two samples never cuts a step
/// edge the samples themselves would miss.
Vector3d swingPoint(const Vector3d& from, const Vector3d& to, double tau, double dtau, const Terrain& terrain,
                    double clearance) {
  const auto along = [&](double t) -> Vector3d { return from + blend(std::clamp(t, 0.0, 1.0)) * (to - from); };
  Vector3d p = along(tau);
  const Vector3d a = along(tau - dtau), b = along(tau + dtau);
  const double wanted = std::ceil((b - a).head<2>().norm() / kSwingGroundSpacing);  // NaN when diverged
  const int steps = wanted < kSwingGroundSamples ? std::max(1, static_cast<int>(wanted))
                                                 : static_cast<int>(kSwingGroundSamples);
  double ground = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const Vector3d q = a + (b - a) * (static_cast<double>(k) / steps);
    ground = std::max(ground, terrain.height(q.x(), q.y()));
  }
  p.z() = std::max(p.z(), ground) + 4.0 * tau * (1.0 - tau) * clearance;
  return p;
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
  const Terrain& terrain = *s.environment.terrain;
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
      if (before && after) {
        // τ runs over the swing's time, the optimized time where the steps are variables.
        const auto at = [&](int knot) {
          return L.hasDurations() ? plan.time[static_cast<std::size_t>(knot)] : static_cast<double>(knot);
        };
        const double inverse = 1.0 / (at(after->first_interval) - at(before->last_interval));
        const double dtau = (at(i + 1) - at(i)) * inverse;
        const double tau = (at(i) - at(before->last_interval)) * inverse;
        foot = swingPoint(before->position, after->position, tau, dtau, terrain, s.robot.swing_height);
      } else if (before || after) {
        foot = (before ? before : after)->position;
      } else {
        // A leg that never touches down hangs at its nominal place under the CoM.
        foot = plan.com[static_cast<std::size_t>(i)] + s.robot.legs[static_cast<std::size_t>(leg)].nominal;
      }
    }
  }
  plan.external_force = pp.reference.external_force;
  plan.objective = pp.problem.objective(x.data());
  plan.objective_terms = pp.problem.objectiveTerms(x.data());
  for (const char* term : {"lin_mom", "ang_mom", "force", "foothold"}) plan.objective_terms.emplace(term, 0.0);
  return plan;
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
