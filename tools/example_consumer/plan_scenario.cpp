/// Plans a scenario through kleg's public API and prints where the feet go:
///   plan_scenario SCENARIO.yaml [SOLVER]
#include <kleg/core/output/plan.h>
#include <kleg/core/problem/planning_problem.h>
#include <kleg/phases/scenario_loader.h>
#include <kleg/solvers/solver_registry.h>

#include <cstdio>
#include <memory>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml [SOLVER]\n", argv[0]);
    return 2;
  }
  try {
    auto scenario = std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(argv[1]));
    const kleg::PlanningProblem problem = kleg::assemble(scenario);
    const auto solver = kleg::makeSolver(argc > 2 ? argv[2] : scenario->solver.name);
    if (!solver) {
      std::fprintf(stderr, "unknown solver\n");
      return 2;
    }
    kleg::SolverOptions options = scenario->solver;
    options.verbose = false;
    const kleg::SolverResult result = solver->solve(problem.problem, options);
    const kleg::Plan plan = kleg::extractPlan(problem, result.x);
    std::printf("%s\n", result.brief().c_str());
    for (const kleg::PlannedFoothold& f : plan.footholds)
      std::printf("%-4s %3d..%-3d (%.3f, %.3f, %.3f)\n", scenario->robot.legs[f.leg].name.c_str(), f.first_interval,
                  f.last_interval, f.position.x(), f.position.y(), f.position.z());
    return result.converged() ? 0 : 1;
  } catch (const kleg::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
