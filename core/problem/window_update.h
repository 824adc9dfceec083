#pragma once
/// A receding window moved to another start without being assembled again:
/// windows of one shape have the same variables, rows and patterns, and
/// differ only in data — the fixed values of the initial state and of the
/// stance feet, the targets of the tracking costs, and the initial guess.

#include <memory>
#include <string>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {

/// What fixes the structure of a window's problem, as a key: the model, the
/// phases it covers (type, duration, legs, intervals), whether it reaches
/// the end, the stance feet that start it, and the data some blocks keep
/// in their pattern (the reference heading of the reachability rows, the
/// known external force of the dynamics rows; with optimized swings off flat
/// ground, the window's start, since each air run's swing terrain is built
/// around its footholds). Two windows with the same
/// shape differ only in what updateWindow writes.
std::string windowShape(const Scenario& window);

/// Makes `problem` (assembled for a window of the same shape) the problem of
/// `window`: what assemble(window) would give, without the assembly.
/// Throws std::logic_error when the shapes differ.
void updateWindow(PlanningProblem& problem, std::shared_ptr<const Scenario> window);
/// updateWindow where the caller has found the shapes equal (a replanner
/// keeps its problems by windowShape): they are not computed again.
void updateSameShapeWindow(PlanningProblem& problem, std::shared_ptr<const Scenario> window);

}  // namespace kleg
