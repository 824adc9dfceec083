/// `kleg check`: validate the scenario and report the problem size.
#include <cstdio>

#include "commands.h"

namespace kleg::cli {

int runCheck(const ScenarioArguments& arguments) {
  const PreparedProblem prepared = prepare(arguments);
  const Scenario& s = *prepared.scenario;
  const PlanningProblem& pp = *prepared.problem;
  std::printf("%s: valid\n", s.file.c_str());
  std::printf("scenario %s: %d legs, mass %.4g kg, horizon %.4g s, dt %.4g s, %d intervals, %zu phases, "
              "%zu contact runs\n",
              s.name.c_str(), s.robot.legCount(), s.robot.mass, s.gait.duration(), s.gait.dt,
              pp.layout.interval_count, s.gait.phases.size(), pp.layout.schedule->runs().size());
  std::printf("terrain %s, solver %s, planner %s\n", s.environment.terrain->type().c_str(), s.solver.name.c_str(),
              s.planner.enabled ? s.planner.planner.c_str() : "off");
  std::printf("problem: %d variables, %d constraints, %d Jacobian nonzeros, %d Hessian nonzeros\n",
              pp.problem.variableCount(), pp.problem.constraintCount(), pp.problem.jacobianPattern().nonZeros(),
              pp.problem.hessianPattern().nonZeros());
  return kConverged;
}

}  // namespace kleg::cli
