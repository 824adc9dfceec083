#pragma once
/// The elastic stance of a receding window. A window starts from a measured
/// state with the feet already down where they stand, and each of them
/// stays there for the rest of its contact run. After a push has pitched the
/// body, the reach box of such a foot can lie out of reach: at the window's
/// first interval, where the data alone fix the row, and over the next
/// intervals of the run, which the body cannot turn back in time for. Where
/// the orientation is a variable (rigid_body) every reach row of a held
/// foot over that run takes an exact L1 slack,
///
///   min f + ρ Σ (s⁺ + s⁻)  s.t.  l ≤ g − s⁺ + s⁻ ≤ u,  s± ≥ 0,
///
/// so that the window always has a solution, the slack its distance from
/// the boxes; for ρ above the multipliers those rows take, a window that
/// meets its boxes keeps its optimum. The slacks are part of the window's
/// shape whether they are needed or not, so its patterns, and a solver's
/// analysis of them, stay from tick to tick; each pair belongs to the stage
/// of its row's knot. Plans never have them (task.elastic_start), nor the
/// windows of a box turned by the reference heading alone, which the body
/// cannot pitch away: as columns of the stages' fronts, slacks over the
/// held run cost the centroidal loop of quadruped_mpc 15 to 30 % a tick,
/// and only on the first interval, where the next window has none to
/// start them from, 0.8 iterations a tick; none of its windows needs one.

#include <Eigen/Core>

#include "kleg/core/model/layout.h"

namespace kleg {

/// The block of the stance feet's reach boxes (either model's).
constexpr const char* kReachBlock = "reachability";

/// ρ, per metre of slack, in the objective's units. On quadruped_mpc as a
/// rigid body (solved to 1e-6, the rows hard) the held feet's reach rows
/// take multipliers up to 25 away from the push, and from 43 to 8 218 in
/// the windows under it; with ρ = 300 the loop's windows take slack only
/// where the push has put a held foot out of reach (9 of 180, at most
/// 19 mm). A ρ of 10³ or 10⁴ leaves 5 or 3 of the 180 windows failed
/// (restoration lets s⁺ and s⁻ grow together), 300 none.
constexpr double kStartSlackPenalty = 300.0;

/// The slack a window's solution uses.
struct StartSlack {
  double largest = 0.0;  ///< [m] the largest s⁺ + s⁻ of a row beyond the tolerance (0: none)
  int rows = 0;          ///< the rows whose slack is beyond it
};

/// What the solution `x` of a window of `layout` uses of its slacks: a row
/// counts where s⁺ + s⁻ exceeds `tolerance` (the solve's: an interior point
/// leaves a slack nobody needs at about μ/ρ, not 0).
StartSlack startSlackOf(const Layout& layout, const Eigen::VectorXd& x, double tolerance);

}  // namespace kleg
