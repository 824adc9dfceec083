#pragma once
/// Before assembly: can the reach boxes hold the feet at the written timing
/// at all? With the heading fixed, the reach rows, the boundary conditions
/// and the terrain contact on level ground are, per axis of the heading
/// frame, difference constraints between the CoM knots and the footholds:
///
///   |u_p − c_i^a| ≤ b_λ^a   (u_p = (Rᵀ S_p)^a − r_λ^a, λ's run p down on interval i)
///   c_0 = c_start,  c_N^{x,y} = goal (task.final.com_xy)
///   S_p^z = h0  (the ground's height)
///
/// With a force limit the momentum links neighbouring knots too: on level
/// ground |F^a| ≤ μ f_max (|cos ψ| + |sin ψ|) per foot, so |l_i^a| is at most
/// the impulse summed from the start (l_0 = 0) or to the end (l_N = 0 with
/// final.rest), and |c_{i+1}^a − c_i^a| = Δt |l_i^a| / m is bounded (eq 5).
/// Such a system is solvable exactly: along x and y the goal is in reach iff
/// its distance is at most the shortest path from knot 0 to knot N through
/// these bounds; along z iff at every knot the heights each foot down asks of
/// the CoM meet, and meet c_0^z at the start. A necessary condition only:
/// every plan the NLP can find satisfies it.

#include <string>

#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// Why the check does not apply to a scenario, or empty when it does: the
/// heading must be fixed (terrain pass off, start_yaw = yaw), the model one
/// whose box turns with that heading (not rigid_body), the durations as
/// written, the plan a fresh start, the terrain level and every phase built in.
std::string reachCheckSkipped(const Scenario& scenario);

/// What the check found: empty `key` when the reach boxes can hold the feet,
/// else the dotted key to name and the one-line reason.
struct ReachVerdict {
  std::string key;
  std::string message;
};

ReachVerdict reachVerdict(const Scenario& scenario);

/// Once the gait is built: InputError at the verdict's key when the boxes
/// cannot hold the feet at the written timing.
void checkReachAtTiming(const Scenario& scenario);

}  // namespace kleg
