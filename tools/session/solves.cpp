#include "kleg/tools/session/solves.h"

#include <algorithm>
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
namespace {

/// The optimized-swing problem's start from the drawn one's solve: every
/// variable block both have (by name) and its bound multipliers, the drawn
/// rows' multipliers (its blocks come first, the swing blocks after them),
/// its barrier; P and the swing rows' multipliers stay the guess's.
StartPoint startFromDrawn(const Problem& optimized, const Problem& drawn, const SolverResult& solved) {
  StartPoint start;
  start.x = optimized.initialGuess();
  const bool bounds = solved.lower_multipliers.size() == drawn.variableCount() &&
                      solved.upper_multipliers.size() == drawn.variableCount();
  if (bounds) {
    start.lower_multipliers = Eigen::VectorXd::Zero(optimized.variableCount());
    start.upper_multipliers = Eigen::VectorXd::Zero(optimized.variableCount());
  }
  for (const VariableBlock& to : optimized.variableBlocks())
    for (const VariableBlock& from : drawn.variableBlocks())
      if (from.name == to.name && from.size == to.size) {
        start.x.segment(to.offset, to.size) = solved.x.segment(from.offset, from.size);
        if (!bounds) continue;
        start.lower_multipliers.segment(to.offset, to.size) = solved.lower_multipliers.segment(from.offset, from.size);
        start.upper_multipliers.segment(to.offset, to.size) = solved.upper_multipliers.segment(from.offset, from.size);
      }
  bool aligned = bounds && solved.row_multipliers.size() == drawn.constraintCount() &&
                 drawn.constraintBlocks().size() <= optimized.constraintBlocks().size();
  for (std::size_t b = 0; aligned && b < drawn.constraintBlocks().size(); ++b)
    aligned = drawn.constraintBlocks()[b]->name() == optimized.constraintBlocks()[b]->name();
  if (!aligned) {
    start.lower_multipliers.resize(0);
    start.upper_multipliers.resize(0);
    return start;
  }
  start.row_multipliers = optimized.initialMultipliers();
  start.row_multipliers.head(drawn.constraintCount()) = solved.row_multipliers;
  start.barrier = solved.barrier;
  return start;
}

}  // namespace

Solves solvePrepared(PreparedProblem& prepared, const std::string& solver, const SolverOptions& options,
                     const std::function<void(SolverOptions&)>& before_final) {
  Solves solves;
  std::optional<StartPoint> start;
  if (prepared.relaxed && prepared.scenario->solver.warm_start == "drawn") {
    SolverOptions first = options;
    first.tolerance = std::max(options.tolerance, kDrawnStartTolerance);
    solves.relaxed = makeSolver(solver)->solve(prepared.relaxed->problem, first);
    if (solves.relaxed->usable())
      start = startFromDrawn(prepared.problem->problem, prepared.relaxed->problem, *solves.relaxed);
  } else if (prepared.relaxed) {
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
  const std::unique_ptr<Solver> final_solver = makeSolver(solver);
  solves.result = start ? final_solver->solveFrom(prepared.problem->problem, final_options, *start)
                        : final_solver->solve(prepared.problem->problem, final_options);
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
