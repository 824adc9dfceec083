#pragma once
/// The tail of a shifted start: the knots a window reaches beyond the
/// previous window, whose guess would otherwise be the reference, with
/// the dynamics rows between them and the shifted knots violated by the
/// jump. Each is continued from the knot before it by one explicit Euler
/// step of eq. (4) of docs/model.md with its interval's forces and
/// footholds as the start holds them, so that the tail's dynamics rows hold
/// at the start and a tick's first step is spent on the new interval's
/// optimality rather than on its feasibility.

#include <Eigen/Core>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/replan/plant.h"

namespace kleg {

/// Rolls the knots of `next` (a window from interval `first` of `plan`)
/// that `from` maps to no variable of the previous window (ShiftMap::
/// variables: −1) out of the last knot it maps, in `x`, by `model`'s rate
/// (the plan's own, Plant(plan)) and the plan's known forces at the CoM.
/// The first knot is never rolled: it is the measured state's.
void rollOutShiftedTail(const Scenario& plan, const Plant& model, const PlanningProblem& next, int first,
                        const std::vector<int>& from, Eigen::VectorXd& x);

}  // namespace kleg
