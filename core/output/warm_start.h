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

/// solver.warm_start "drawn": the tolerance of the drawn-swing solve that
/// starts the optimized one. The stairs and stones solve fastest from it
/// (kleg_bench_swing --starts, docs/solvers.md).
constexpr double kDrawnStartTolerance = 0.1;

/// The model of the solve solver.warm_start runs first: point_mass, or the
/// scenario's own for "drawn".
Model warmStartModel(const Scenario& scenario);
/// Its robot.swing: "drawn" for warm_start "drawn", else the scenario's.
const char* warmStartSwing(const Scenario& scenario);

}  // namespace kleg
