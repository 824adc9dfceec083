#pragma once
/// A solved plan in physical terms, read back out of the decision vector:
/// what solution.json holds (docs/outputs.md).

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"

namespace kleg {

struct PlannedFoothold {
  int leg = 0;
  int first_interval = 0;
  int last_interval = 0;  ///< inclusive
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d desired = Eigen::Vector3d::Zero();
};

struct Plan {
  std::vector<double> time;             ///< t_i, knots: iΔt, or the optimized cumulative times
  std::vector<double> step;             ///< per interval, the length it lasts: Δt, or h_p = d_p / n_p [s]
  /// Per phase (optimized durations only; empty otherwise): the written d_p⁰
  /// and the optimized d_p [s].
  std::vector<double> written_durations;
  std::vector<double> durations;
  std::vector<Eigen::Vector3d> com;     ///< c_i
  std::vector<Eigen::Vector3d> lin_mom; ///< l_i
  std::vector<Eigen::Vector3d> ang_mom; ///< k_i; for point_mass, eq (7) integrated from F and S
  std::vector<Eigen::Vector3d> orientation;  ///< θ_i = (roll, pitch, yaw) (rigid_body; empty otherwise)
  std::vector<std::vector<bool>> contact;             ///< [N][K]
  std::vector<std::vector<Eigen::Vector3d>> force;    ///< [N][K], zero off contact
  std::vector<std::vector<Eigen::Vector3d>> foot;     ///< [N][K], foothold or swing path, at knot i
  std::vector<Eigen::Vector3d> final_foot;            ///< [K], the foot at knot N
  std::vector<PlannedFoothold> footholds;             ///< by leg, then time
  std::vector<Eigen::Vector3d> external_force;        ///< [N]
  double objective = 0.0;
  std::map<std::string, double> objective_terms;      ///< lin_mom, ang_mom, force, foothold (, orientation)
};

Plan extractPlan(const PlanningProblem& problem, const Eigen::VectorXd& x);

/// The foot of `leg` at knot i = 0..N: foot[i], and final_foot at knot N.
const Eigen::Vector3d& footAtKnot(const Plan& plan, std::size_t knot, std::size_t leg);
/// Whether `leg` is off the ground at knot i: on interval i, and at knot N on interval N − 1.
bool inAirAtKnot(const Plan& plan, std::size_t knot, std::size_t leg);
/// `swing` of solution.json, [N+1][K]: footAtKnot where the leg is in the
/// air, nothing where it is in contact.
std::vector<std::vector<std::optional<Eigen::Vector3d>>> swingFeet(const Plan& plan);

/// How far the drawn swing arcs leave their reach boxes (docs/outputs.md).
struct SwingExcursion {
  double distance = 0.0;  ///< the largest, over the knots inside every arc and the three axes, of |q − r_λ| − b_λ [m]
  int leg = -1;           ///< the leg of that knot; −1 when every drawn knot is inside its box
  double time = 0.0;      ///< t_i of that knot [s]
};

/// The worst excursion of the arcs of `plan` (knots strictly between a
/// lift-off and its touch-down) beyond the box r_λ ± b_λ around c_i, in the
/// frame the model's reach rows use: R(ψ_i), or R(θ_i) with a base orientation.
SwingExcursion worstSwingExcursion(const PlanningProblem& problem, const Plan& plan);

/// One extreme of the swing feet: its value, and the leg and time of the knot.
struct SwingExtreme {
  double value = 0.0;  ///< [m]
  int leg = -1;        ///< −1 when the plan has no swing knot
  double time = 0.0;   ///< t_i [s]
};

/// The swing feet against their reach boxes and the ground (docs/outputs.md,
/// summary.txt), over the knots where a foot is in the air away from its
/// footholds: with drawn swings those inside each arc, with optimized swings
/// those whose P is a variable.
struct SwingCheck {
  int knots = 0;           ///< how many (leg, knot) pairs were checked
  SwingExtreme reach;      ///< the largest |q − r_λ| − b_λ over the three axes: > 0 outside the box, ≤ 0 inside
  SwingExtreme clearance;  ///< the smallest p^z − h(p^x, p^y) above the terrain h itself
};

SwingCheck checkSwings(const PlanningProblem& problem, const Plan& plan);
/// "swing feet (optimized), 96 knots: inside the reach box by at least 0.012 m (LF, t = 0.520 s), at least
/// 0.03 m above the terrain (RH, t = 1.100 s)", or "up to 0.09 m beyond the reach box" and "down to … below
/// the terrain" where they are outside; empty without swing knots.
std::string swingCheckLine(const PlanningProblem& problem, const SwingCheck& check);

/// k_i from eq (7) integrated from k_0 = 0 with the forces and footholds of
/// x, one per knot: what a plan without angular momentum variables implies.
std::vector<Eigen::Vector3d> integratedAngularMomentum(const PlanningProblem& problem, const Eigen::VectorXd& x);

/// Integrates eqs (5)–(7), and (8) for rigid_body, forward from the solved
/// c_0, l_0, k_0 (θ_0) with the solved forces and footholds; returns the
/// largest difference to the solved states over every knot and component.
double resimulationError(const PlanningProblem& problem, const Plan& plan);

}  // namespace kleg
