#include "kleg/tools/session/solves.h"

#include <cstdio>
#include <exception>
#include <utility>

#include "kleg/core/diagnosis/diagnosis.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/solvers/solver_registry.h"
#ifdef KLEG_WITH_URDF_ROBOTS
#include "kleg/tools/robot/robot_module.h"
#endif

namespace kleg::session {

Solves solvePrepared(PreparedProblem& prepared, const std::string& solver, const SolverOptions& options,
                     const std::function<void(SolverOptions&)>& before_final) {
  Solves solves;
  if (prepared.relaxed) {
    solves.relaxed = makeSolver(solver)->solve(prepared.relaxed->problem, options);
    // The plain guess is the relaxation's own: an unusable relaxed solution
    // (NaN, say) starts the problem from that.
    Problem& problem = prepared.problem->problem;
    const PlanningProblem& relaxed = *prepared.relaxed;
    Eigen::VectorXd guess = problem.initialGuess();
    if (solves.relaxed->usable()) guess = warmStartGuess(relaxed, solves.relaxed->x, *prepared.problem);
    else guess = warmStartGuess(relaxed, relaxed.problem.initialGuess(), *prepared.problem);
    problem.setInitialGuess(guess);
  }
  SolverOptions final_options = options;
  if (before_final) before_final(final_options);
  solves.result = makeSolver(solver)->solve(prepared.problem->problem, final_options);
  return solves;
}

void diagnoseSolve(const PreparedProblem& prepared, Solves& solves, const std::string& solver,
                   const SolverOptions& options) {
  if (!needsDiagnosis(*prepared.problem, solves.result)) return;
  const std::string elastic_solver = solver == "ceres" ? "kleg-ipm" : solver;
  Eigen::VectorXd least_infeasible;
  solves.diagnosis = diagnose(
      *prepared.problem, solves.result, options,
      [&](const Problem& problem, const SolverOptions& elastic, const Eigen::VectorXd& x) {
        StartPoint start;
        start.x = x;
        return makeSolver(elastic_solver)->solveFrom(problem, elastic, start);
      },
      &least_infeasible);
  adoptElasticOptimum(prepared.problem->problem, std::move(least_infeasible), solves.result);
}

std::optional<JointSpacePlan> planJointSpace(const PlanningProblem& problem, const Plan& plan) {
  const Scenario& scenario = *problem.scenario;
  if (!scenario.urdf_robot) return std::nullopt;
#ifdef KLEG_WITH_URDF_ROBOTS
  try {
    const RobotModule& robot = robotModule();
    return robot.plan_in_joint_space(*scenario.urdf_robot, plan, robot.joint_space_options(problem));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kleg: joint space skipped: %s: %s\n", scenario.urdf_robot->urdf.c_str(), e.what());
  }
#else
  (void)plan;  // a scenario with robot.urdf does not load without the robot layer
#endif
  return std::nullopt;
}

}  // namespace kleg::session
