#include "kleg/tools/replan/replanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "kleg/solvers/solver.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void copyKnot(const Eigen::VectorXd& from, int from_index, Eigen::VectorXd& to, int to_index) {
  if (from_index >= 0 && to_index >= 0) to.segment<3>(to_index) = from.segment<3>(from_index);
}

}  // namespace

PlantInput WindowSolve::inputOn(int interval) const {
  const Layout& L = problem->layout;
  PlantInput input;
  input.contact.assign(static_cast<std::size_t>(L.leg_count), false);
  input.force.assign(static_cast<std::size_t>(L.leg_count), Eigen::Vector3d::Zero());
  input.foothold.assign(static_cast<std::size_t>(L.leg_count), Eigen::Vector3d::Zero());
  for (int leg = 0; leg < L.leg_count; ++leg) {
    if (!L.schedule->inContact(interval, leg)) continue;
    const auto l = static_cast<std::size_t>(leg);
    input.contact[l] = true;
    input.force[l] = result.x.segment<3>(L.forceIndex(interval, leg));
    input.foothold[l] = result.x.segment<3>(L.footholdIndex(interval, leg));
  }
  return input;
}

Eigen::Vector3d WindowSolve::comAt(int knot) const { return result.x.segment<3>(problem->layout.comIndex(knot)); }

Eigen::VectorXd shiftedStart(const PlanningProblem& previous, int previous_first, const Eigen::VectorXd& x,
                             const PlanningProblem& next, int next_first) {
  const Layout& P = previous.layout;
  const Layout& L = next.layout;
  const int shift = next_first - previous_first;
  Eigen::VectorXd guess = next.problem.initialGuess();
  for (int i = 0; i < L.knot_count; ++i) {
    const int j = i + shift;
    if (j < 0 || j >= P.knot_count) continue;
    copyKnot(x, P.comIndex(j), guess, L.comIndex(i));
    copyKnot(x, P.linMomIndex(j), guess, L.linMomIndex(i));
    if (P.hasAngularMomentum() && L.hasAngularMomentum()) copyKnot(x, P.angMomIndex(j), guess, L.angMomIndex(i));
    if (P.hasOrientation() && L.hasOrientation()) copyKnot(x, P.orientationIndex(j), guess, L.orientationIndex(i));
  }
  for (int i = 0; i < L.interval_count; ++i) {
    const int j = i + shift;
    if (j < 0 || j >= P.interval_count) continue;
    for (int leg = 0; leg < L.leg_count; ++leg) {
      if (!L.schedule->inContact(i, leg) || !P.schedule->inContact(j, leg)) continue;
      copyKnot(x, P.forceIndex(j, leg), guess, L.forceIndex(i, leg));
      copyKnot(x, P.footholdIndex(j, leg), guess, L.footholdIndex(i, leg));
    }
  }
  return guess;
}

Replanner::Replanner(std::shared_ptr<const Scenario> plan, const ReplanSettings& settings,
                     const SolverOptions& options)
    : plan_(std::move(plan)), settings_(settings), options_(options), solver_(makeSolver(options.name)) {
  if (plan_->planner.enabled) throw std::invalid_argument("replanning needs planner.enabled: false");
  if (!(settings_.horizon > 0.0)) throw std::invalid_argument("the replanning horizon must be positive");
  window_intervals_ = std::max(1, static_cast<int>(std::floor(settings_.horizon / plan_->gait.dt + 1e-9)));
}

Replanner::~Replanner() = default;

WindowSolve Replanner::solve(int first, const BodyState& state, const std::map<int, Eigen::Vector3d>& stance_feet) {
  const auto start = std::chrono::steady_clock::now();
  const double dt = plan_->gait.dt;
  auto window = std::make_shared<Scenario>(*plan_);
  window->task.start_time = first * dt;
  window->task.end_time = std::min(first + window_intervals_, plan_->gait.intervalCount()) * dt;
  window->task.start_state.com = state.com;
  window->task.start_state.lin_mom = state.lin_mom;
  window->task.start_state.ang_mom = state.ang_mom;
  if (plan_->model == Model::rigid_body) window->task.start_state.orientation = state.orientation;
  window->task.stance_feet = stance_feet;
  window->solver.warm_start.clear();
  auto problem = std::make_shared<PlanningProblem>(assemble(window));

  WindowSolve tick;
  tick.first = first;
  if (settings_.warm_start && previous_) {
    Eigen::VectorXd guess = shiftedStart(*previous_->problem, previous_->first, previous_->result.x, *problem, first);
    problem->problem.setInitialGuess(guess);
    tick.warm = true;
  }
  tick.problem = problem;
  tick.setup_seconds = secondsSince(start);
  tick.result = solver_->solve(problem->problem, options_);
  if (tick.result.usable()) previous_ = tick;
  return tick;
}

}  // namespace kleg
