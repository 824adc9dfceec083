#include "kleg/tools/replan/closed_loop.h"

#include <algorithm>

#include "kleg/solvers/solver.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg {
namespace {

Eigen::Vector3d sumAt(const std::vector<ExternalPush>& pushes, double t) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const ExternalPush& push : pushes)
    if (push.actsAt(t)) total += push.force;
  return total;
}

BodyState startState(const PlanningProblem& pp, const Eigen::VectorXd& x) {
  const Layout& L = pp.layout;
  BodyState s;
  s.com = x.segment<3>(L.comIndex(0));
  s.lin_mom = x.segment<3>(L.linMomIndex(0));
  if (L.hasAngularMomentum()) s.ang_mom = x.segment<3>(L.angMomIndex(0));
  if (L.hasOrientation()) s.orientation = x.segment<3>(L.orientationIndex(0));
  return s;
}

}  // namespace

Eigen::Vector3d pushAt(const Scenario& scenario, double t) { return sumAt(scenario.simulation.pushes, t); }
Eigen::Vector3d knownForceAt(const Scenario& scenario, double t) {
  return sumAt(scenario.environment.external_forces, t);
}

int ClosedLoopRun::missedDeadlines() const {
  return static_cast<int>(std::count_if(ticks.begin(), ticks.end(), [](const TickRecord& t) { return t.missed_deadline; }));
}

int ClosedLoopRun::assembledWindows() const {
  return static_cast<int>(std::count_if(ticks.begin(), ticks.end(), [](const TickRecord& t) { return t.assembled; }));
}

int ClosedLoopRun::failedSolves() const {
  return static_cast<int>(std::count_if(ticks.begin(), ticks.end(),
                                        [](const TickRecord& t) { return t.status != SolverStatus::kConverged; }));
}

ClosedLoopRun runClosedLoop(std::shared_ptr<const Scenario> scenario, const SolverOptions& options,
                            const ClosedLoopSettings& settings,
                            const std::function<void(const TickRecord&, int tick_count)>& progress) {
  const Scenario& s = *scenario;
  const double dt = s.gait.dt;
  const int N = s.gait.intervalCount();
  const int m = std::max(1, settings.tick_intervals);
  const int first0 = static_cast<int>(std::lround(s.task.start_time / dt));
  const Plant plant(s, settings.plant_step);

  ClosedLoopRun run;
  run.tick_seconds = m * dt;
  const double deadline = settings.deadline > 0.0 ? settings.deadline : run.tick_seconds;
  run.first_problem = std::make_shared<PlanningProblem>(assemble(scenario));
  run.first_plan = makeSolver(options.name)->solve(run.first_problem->problem, options);
  if (!run.first_plan.usable()) return run;
  const Layout& F = run.first_problem->layout;
  const BodyState start = startState(*run.first_problem, run.first_plan.x);

  // The open-loop replay: the first plan's inputs, interval by interval.
  WindowSolve first;
  first.problem = run.first_problem;
  first.result = run.first_plan;
  BodyState replay = start;
  for (int i = 0; i < F.interval_count; ++i) {
    if (i % m == 0) run.open_loop.push_back(replay);
    PlantInput input = first.inputOn(i);
    const double t_mid = (first0 + i + 0.5) * dt;
    input.external = knownForceAt(s, t_mid) + pushAt(s, t_mid);
    replay = plant.advance(replay, input, dt);
  }
  run.open_loop.push_back(replay);

  Replanner replanner(scenario, settings.replan, options);
  BodyState state = start;
  std::map<int, Eigen::Vector3d> down(s.task.stance_feet);  // the feet on the ground now
  std::optional<WindowSolve> good;
  const int ticks = (N - first0 + m - 1) / m;
  for (int k = 0; k < ticks; ++k) {
    const int first = first0 + k * m;
    TickRecord record;
    record.time = first * dt;
    record.state = state;
    record.planned_com = run.first_plan.x.segment<3>(F.comIndex(first - first0));
    // A window of one interval cannot meet the final conditions from a
    // measured state (c_N follows from c_0 and l_0): the last interval runs
    // on the plan before it.
    const bool last = N - first < 2 && good;
    const WindowSolve tick = last ? *good : replanner.solve(first, state, down);
    record.solve_seconds = tick.result.seconds;
    record.setup_seconds = tick.setup_seconds;
    record.iterations = tick.result.iterations;
    record.status = tick.result.status;
    record.warm = tick.warm;
    record.assembled = !last && tick.assembled;
    record.missed_deadline = !last && tick.setup_seconds + tick.result.seconds > deadline;
    if (last) record.solve_seconds = record.setup_seconds = 0.0, record.iterations = 0;
    if (tick.result.converged()) good = tick;
    record.held = last || !tick.result.converged();
    // A failed tick holds the last good plan at the same absolute time.
    const WindowSolve& use = record.held && good ? *good : tick;
    const int interval = std::min(first - use.first, use.problem->layout.interval_count - 1);
    record.input = use.inputOn(interval);
    const double t_mid = (first + 0.5 * m) * dt;
    record.push = pushAt(s, t_mid);
    record.input.external = knownForceAt(s, t_mid) + record.push;
    // The feet that stay down keep their place; new ones stand where planned.
    std::map<int, Eigen::Vector3d> next;
    for (std::size_t leg = 0; leg < record.input.contact.size(); ++leg) {
      if (!record.input.contact[leg]) continue;
      const auto was = down.find(static_cast<int>(leg));
      next[static_cast<int>(leg)] = was != down.end() ? was->second : record.input.foothold[leg];
      record.input.foothold[leg] = next[static_cast<int>(leg)];
    }
    down = std::move(next);
    state = plant.advance(state, record.input, std::min(m, N - first) * dt);
    run.ticks.push_back(record);
    if (progress) progress(run.ticks.back(), ticks);
  }
  run.final_state = state;
  return run;
}

}  // namespace kleg
