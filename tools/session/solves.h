#pragma once
/// The solve of a prepared problem, after the point-mass relaxation or the
/// drawn-swing plan that starts it when the scenario asks for one
/// (solver.warm_start).

#include <functional>
#include <optional>
#include <string>

#include "kleg/core/output/joint_space_plan.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/solve/solver_options.h"
#include "kleg/core/solve/solver_result.h"
#include "kleg/tools/session/prepared_problem.h"

namespace kleg::session {

struct Solves {
  SolverResult result;                  ///< the scenario's model
  std::optional<SolverResult> relaxed;  ///< the point-mass or drawn-swing solve that started it
  /// The elastic problem's reading of a solve that ended infeasible (or not
  /// converged with rows violated): core/diagnosis/diagnosis.h.
  std::optional<Diagnosis> diagnosis;
};

/// Solves the relaxation (when prepared) with `options`, starts the problem
/// from its solution and solves it; `before_final` adjusts the options of the
/// final solve (a deadline that shrank meanwhile), if given.
Solves solvePrepared(PreparedProblem& prepared, const std::string& solver, const SolverOptions& options,
                     const std::function<void(SolverOptions&)>& before_final = {});

/// The diagnosis of a final solve that needs one (needsDiagnosis): the
/// elastic problem solved with `solver` (kleg-ipm for ceres, whose residual
/// form cannot carry the elastic problem's linear penalty) and `options`,
/// into solves.diagnosis; nothing for a solve that does not need one.
void diagnoseSolve(const PreparedProblem& prepared, Solves& solves, const std::string& solver,
                   const SolverOptions& options);

/// The plan in joint space of a robot read from its URDF (robot.urdf), after
/// the solve; none for a robot written by hand. A pass that fails (the URDF
/// changed or went away since the scenario was read) is skipped with one
/// line on the standard error, as a figure is: the plan's files stand.
std::optional<JointSpacePlan> planJointSpace(const PlanningProblem& problem, const Plan& plan);

}  // namespace kleg::session
