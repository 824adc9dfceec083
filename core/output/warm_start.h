#pragma once
/// A warm start: the solution of the point-mass relaxation, read as the point
/// another model of the same scenario starts from (docs/model.md). Both
/// problems come from one terrain pass and one contact schedule
/// (assembleModels), so c, l, F and S correspond one to one; k, which the
/// relaxation has not, is eq (7) integrated with its F and S, and θ keeps its
/// reference θ_d.

#include <Eigen/Core>

#include "kleg/core/problem/planning_problem.h"

namespace kleg {

/// The initial guess of `target` made from `relaxed`'s solution x; every
/// other variable keeps target's own initial value. Throws std::invalid_argument
/// when the two problems do not share horizon, legs and contact runs.
Eigen::VectorXd warmStartGuess(const PlanningProblem& relaxed, const Eigen::VectorXd& x, const PlanningProblem& target);

}  // namespace kleg
