#include "kleg/replan/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "kleg/core/input/error.h"

#include "kleg/solvers/solver.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg {
namespace {

/// The state a solution `x` of `pp` has at knot `knot`.
BodyState startState(const PlanningProblem& pp, const Eigen::VectorXd& x, int knot = 0) {
  const Layout& L = pp.layout;
  BodyState s;
  s.com = x.segment<3>(L.comIndex(knot));
  s.lin_mom = x.segment<3>(L.linMomIndex(knot));
  if (L.hasAngularMomentum()) s.ang_mom = x.segment<3>(L.angMomIndex(knot));
  if (L.hasOrientation()) s.orientation = x.segment<3>(L.orientationIndex(knot));
  return s;
}

}  // namespace

Eigen::Vector3d meanForce(const std::vector<ExternalPush>& forces, double from, double to) {
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  for (const ExternalPush& force : forces) {
    const double overlap = std::min(to, force.start + force.duration) - std::max(from, force.start);
    if (overlap > 0.0) impulse += overlap * force.force;
  }
  return impulse / (to - from);
}

std::string rateFault(const Scenario& plan, double rate) {
  if (!std::isfinite(rate) || rate <= 0.0) return "the rate must be a finite number of ticks per second above 0";
  const double dt = plan.gait.dt, length = planSeconds(plan), tick = 1.0 / rate;
  const std::string what = "a tick (1/rate = " + quantityText(tick, "s") + ")";
  if (tick > length * (1.0 + 1e-9))
    return what + " must be at most the plan's length, T - t_0 = " + quantityText(length, "s");
  // tick/dt is at most the plan's intervals here: the conversion cannot overflow.
  const double intervals = tick / dt;
  if (intervals < 1.0 - 1e-9) return what + " must be at least one interval, gait.dt = " + quantityText(dt, "s");
  if (std::abs(intervals - std::round(intervals)) > 1e-9 * intervals)
    return what + " must be a whole number of gait.dt = " + quantityText(dt, "s");
  return "";
}

int tickIntervalsOf(const Scenario& plan, double rate) {
  return static_cast<int>(std::lround(1.0 / (rate * plan.gait.dt)));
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

int ClosedLoopRun::elasticStarts() const {
  return static_cast<int>(
      std::count_if(ticks.begin(), ticks.end(), [](const TickRecord& t) { return t.start_slack.rows > 0; }));
}

double ClosedLoopRun::largestStartSlack() const {
  double largest = 0.0;
  for (const TickRecord& t : ticks) largest = std::max(largest, t.start_slack.largest);
  return largest;
}

SwingCheck ClosedLoopRun::worstSwings() const {
  SwingCheck worst;
  for (const TickRecord& t : ticks) {
    if (t.swing.knots == 0) continue;
    if (worst.knots == 0 || t.swing.reach.value > worst.reach.value) worst.reach = t.swing.reach;
    if (worst.knots == 0 || t.swing.clearance.value < worst.clearance.value) worst.clearance = t.swing.clearance;
    worst.knots += t.swing.knots;
  }
  return worst;
}

void checkClosedLoop(const Scenario& plan, const ClosedLoopSettings& settings) {
  if (plan.planner.enabled)
    throw std::invalid_argument("planner.enabled: the closed loop replans without the terrain pass");
  if (plan.gait.optimizesDurations())
    throw std::invalid_argument("gait.optimize_durations: the closed loop replans windows of the written durations");
  const double horizon = horizonOf(plan, settings.replan);
  if (const std::string fault = horizonFault(plan, horizon); !fault.empty())
    throw std::invalid_argument("horizon " + quantityText(horizon) + ": " + fault);
  const int intervals = static_cast<int>(std::lround(planSeconds(plan) / plan.gait.dt));
  const int m = settings.tick_intervals;
  if (m < 1 || m > intervals)
    throw std::invalid_argument("tick_intervals " + std::to_string(m) + ": a tick must be 1.." +
                                std::to_string(intervals) + " intervals, within the plan");
  if (!std::isfinite(settings.deadline) || settings.deadline < 0.0)
    throw std::invalid_argument("deadline " + quantityText(settings.deadline) +
                                ": must be a finite number of seconds, at least 0 (0: the tick)");
  if (!std::isfinite(settings.plant_step) || settings.plant_step <= 0.0)
    throw std::invalid_argument("plant_step " + quantityText(settings.plant_step) +
                                ": must be a finite number of seconds above 0");
}

ClosedLoopRun runClosedLoop(std::shared_ptr<const Scenario> scenario, const SolverOptions& options,
                            const ClosedLoopSettings& settings,
                            const std::function<void(const TickRecord&, int tick_count)>& progress) {
  const Scenario& s = *scenario;
  const double dt = s.gait.dt;
  const int N = s.gait.intervalCount();
  const int first0 = static_cast<int>(std::lround(s.task.start_time / dt));
  const int m = settings.tick_intervals;
  checkClosedLoop(s, settings);
  const PlantFactory make_plant = settings.plant ? settings.plant : [&s, &settings](PlantRole) -> std::shared_ptr<RobotPlant> {
    return std::make_shared<CentroidalPlant>(s, settings.plant_step);
  };
  // Every force at the CoM: the known ones the planner is told of and the pushes.
  std::vector<ExternalPush> forces = s.environment.external_forces;
  forces.insert(forces.end(), s.simulation.pushes.begin(), s.simulation.pushes.end());

  Replanner replanner(scenario, settings.replan, options);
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
  first.first = first0;
  first.problem = run.first_problem;
  first.result = run.first_plan;
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point from) {
    return std::chrono::duration<double>(Clock::now() - from).count();
  };
  {
    const auto replay_start = Clock::now();
    const std::shared_ptr<RobotPlant> open_loop = make_plant(PlantRole::kOpenLoop);
    BodyState replay = open_loop->begin(first, start);
    for (int i = 0; i < F.interval_count; ++i) {
      if (i % m == 0) run.open_loop.push_back(replay);
      if (!run.open_loop_fall.empty()) continue;  // it stays where it fell
      replay = open_loop->advance(first, i, 1, first.inputOn(i), (first0 + i) * dt, dt, forces);
      run.open_loop_fall = open_loop->fall();
      if (!run.open_loop_fall.empty()) run.open_loop_fall_time = (first0 + i + 1) * dt;
    }
    run.open_loop.push_back(replay);
    run.open_loop_seconds = seconds_since(replay_start);
  }

  {
    // Every window the ticks will solve, from where the first plan has the
    // robot and its feet: the shapes are the gait's, whatever the state.
    const auto prepare_start = Clock::now();
    std::map<int, Eigen::Vector3d> feet(s.task.stance_feet);
    for (int at = first0; at < N; at += m) {
      for (auto foot = feet.begin(); foot != feet.end();)
        foot = replanner.inContact(at, foot->first) ? std::next(foot) : feet.erase(foot);
      replanner.prepare(at, startState(*run.first_problem, run.first_plan.x, at - first0), feet);
      // The feet down over the tick stay for the next: where they stood, or where planned.
      const PlantInput input = first.inputOn(at - first0);
      std::map<int, Eigen::Vector3d> next;
      for (std::size_t leg = 0; leg < input.contact.size(); ++leg) {
        if (!input.contact[leg]) continue;
        const auto was = feet.find(static_cast<int>(leg));
        next[static_cast<int>(leg)] = was != feet.end() ? was->second : input.foothold[leg];
      }
      feet = std::move(next);
    }
    run.prepared_shapes = replanner.shapeCount();
    run.prepare_seconds = seconds_since(prepare_start);
  }

  const std::shared_ptr<RobotPlant> plant = make_plant(PlantRole::kClosedLoop);
  BodyState state = plant->begin(first, start);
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
    // A foot that has lifted off is no longer a stance foot.
    for (auto foot = down.begin(); foot != down.end();)
      foot = replanner.inContact(first, foot->first) ? std::next(foot) : down.erase(foot);
    const WindowSolve tick = last ? *good : replanner.solve(first, state, down);
    record.solve_seconds = tick.result.seconds;
    record.setup_seconds = tick.setup_seconds;
    record.cpu_seconds = tick.cpu_seconds;
    record.iterations = tick.result.iterations;
    record.status = tick.result.status;
    record.warm = tick.warm;
    if (!last) record.start_slack = tick.start_slack;
    record.assembled = !last && tick.assembled;
    record.missed_deadline = !last && tick.setup_seconds + tick.result.seconds > deadline;
    if (last) record.solve_seconds = record.setup_seconds = record.cpu_seconds = 0.0, record.iterations = 0;
    if (!last && tick.result.usable() && !tick.problem->layout.swing.empty()) {
      record.swing = checkSwings(*tick.problem, extractPlan(*tick.problem, tick.result.x));
      record.swing.reach.time += record.time;  // the window counts from its start
      record.swing.clearance.time += record.time;
    }
    if (tick.result.converged()) good = tick;
    // A window stopped at the replanner's iteration cap gives its last
    // iterate: the plan the solve was converging to, a tick's work on.
    const bool capped = settings.replan.max_iterations > 0 && tick.result.status == SolverStatus::kMaxIterations &&
                        tick.result.usable();
    record.held = last || (!tick.result.converged() && !capped);
    // A failed tick holds the last good plan at the same absolute time.
    const WindowSolve& use = record.held && good ? *good : tick;
    const int interval = std::min(first - use.first, use.problem->layout.interval_count - 1);
    record.input = use.inputOn(interval);
    const int steps = std::min(m, N - first);
    // The feet that stay down keep their place; new ones stand where planned.
    std::map<int, Eigen::Vector3d> next;
    for (std::size_t leg = 0; leg < record.input.contact.size(); ++leg) {
      if (!record.input.contact[leg]) continue;
      const auto was = down.find(static_cast<int>(leg));
      next[static_cast<int>(leg)] = was != down.end() ? was->second : record.input.foothold[leg];
      record.input.foothold[leg] = next[static_cast<int>(leg)];
    }
    const auto advance_start = Clock::now();
    state = plant->advance(use, interval, steps, record.input, first * dt, steps * dt, forces);
    run.plant_seconds.push_back(seconds_since(advance_start));
    // The feet that stay down stand where the plant has them.
    for (auto& [leg, foothold] : next)
      if (const std::optional<Eigen::Vector3d> standing = plant->standingFoot(leg)) foothold = *standing;
    down = std::move(next);
    const double from = first * dt, to = (first + steps) * dt;
    record.push = meanForce(s.simulation.pushes, from, to);
    record.input.external = meanForce(s.environment.external_forces, from, to) + record.push;
    run.ticks.push_back(record);
    if (progress) progress(run.ticks.back(), ticks);
    run.fall = plant->fall();
    if (!run.fall.empty()) {
      run.fall_time = (first + steps) * dt;
      break;
    }
  }
  run.final_state = state;
  return run;
}

}  // namespace kleg
