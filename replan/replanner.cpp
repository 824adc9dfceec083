#include "kleg/replan/replanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "kleg/core/input/error.h"
#include "kleg/core/problem/window_update.h"
#include "kleg/core/solve/solver_status.h"

#include "kleg/solvers/solver_registry.h"

namespace kleg {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// CPU seconds this thread has used.
double threadSeconds() {
  std::timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + quantityText(v.x()) + ", " + quantityText(v.y()) + ", " + quantityText(v.z()) + "]";
}

/// kleg-ipm's settings for a tick where the scenario sets none
/// (docs/solvers.md):
/// - warm_start_bound_push, the push of a start with multipliers inside its
///   bounds: 1e-4 keeps every window of quadruped_mpc's loop solved, 1e-2
///   pushes the held feet's slacks a centimetre out;
/// - max_centrality_correctors: none. On quadruped_mpc's loop they change
///   no tick's iterations (at a tick tolerance of 1e-3, one tick in 1080
///   takes one more without them) and cost 0.5 % (rigid body) to 1.0 %
///   (centroidal) of the ticks' instructions (callgrind); on go2_push's
///   loop in MuJoCo the ticks take 30.4 iterations on average without
///   them, 38.5 with one.
struct TickSetting {
  const char* key;
  double value;
};
constexpr TickSetting kTickSettings[] = {{"warm_start_bound_push", 1e-4}, {"max_centrality_correctors", 0.0}};

/// t_0/Δt: the plan's first interval.
int firstInterval(const Scenario& plan) { return static_cast<int>(std::lround(plan.task.start_time / plan.gait.dt)); }

}  // namespace

double planSeconds(const Scenario& plan) {
  return (plan.gait.intervalCount() - firstInterval(plan)) * plan.gait.dt;
}

double horizonOf(const Scenario& plan, const ReplanSettings& settings) {
  return settings.horizon ? *settings.horizon : std::min(kDefaultHorizon, planSeconds(plan));
}

std::string horizonFault(const Scenario& plan, double horizon) {
  const double dt = plan.gait.dt, length = planSeconds(plan);
  if (!std::isfinite(horizon)) return "the window must be a finite number of seconds";
  if (horizon < dt * (1.0 - 1e-9))
    return "the window must be at least one interval, gait.dt = " + quantityText(dt, "s");
  if (horizon > length * (1.0 + 1e-9))
    return "the window must be at most the plan's length, T - t_0 = " + quantityText(length, "s");
  return "";
}

void WindowSolve::checkIndex(const char* what, int index, int count) const {
  if (index < 0 || index >= count)
    throw std::out_of_range(std::string(what) + " " + std::to_string(index) + " is outside the window: its " + what +
                            "s are 0.." + std::to_string(count - 1));
  if (result.x.size() != problem->problem.variableCount())
    throw std::logic_error(std::string("the window's solve left no solution (status ") + statusName(result.status) +
                           ")");
}

PlantInput WindowSolve::inputOn(int interval) const {
  const Layout& L = problem->layout;
  checkIndex("interval", interval, L.interval_count);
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

Eigen::Vector3d WindowSolve::comAt(int knot) const {
  checkIndex("knot", knot, problem->layout.knot_count);
  return result.x.segment<3>(problem->layout.comIndex(knot));
}

namespace {

/// Per variable of `next`, the variable of `previous` at the same absolute
/// time (knot states and optimized swing feet, forces and footholds of a
/// leg down in both, the slacks of a foot held in both), or −1.
std::vector<int> shiftedVariables(const Layout& P, const Layout& L, int shift, int n) {
  std::vector<int> from(static_cast<std::size_t>(n), -1);
  const auto link = [&](int to_index, int from_index) {
    if (to_index < 0 || from_index < 0) return;
    for (int a = 0; a < 3; ++a) from[static_cast<std::size_t>(to_index + a)] = from_index + a;
  };
  for (int i = 0; i < L.knot_count; ++i) {
    const int j = i + shift;
    if (j < 0 || j >= P.knot_count) continue;
    link(L.comIndex(i), P.comIndex(j));
    link(L.linMomIndex(i), P.linMomIndex(j));
    if (P.hasAngularMomentum() && L.hasAngularMomentum()) link(L.angMomIndex(i), P.angMomIndex(j));
    if (P.hasOrientation() && L.hasOrientation()) link(L.orientationIndex(i), P.orientationIndex(j));
    for (int leg = 0; leg < L.leg_count; ++leg) link(L.swingIndex(i, leg), P.swingIndex(j, leg));
  }
  for (int i = 0; i < L.interval_count; ++i) {
    const int j = i + shift;
    if (j < 0 || j >= P.interval_count) continue;
    for (int leg = 0; leg < L.leg_count; ++leg) {
      if (!L.schedule->inContact(i, leg) || !P.schedule->inContact(j, leg)) continue;
      link(L.forceIndex(i, leg), P.forceIndex(j, leg));
      link(L.footholdIndex(i, leg), P.footholdIndex(j, leg));
    }
  }
  // The slacks of a held foot's reach row, where the previous window held
  // it too.
  for (const StartSlackIndex& to : L.start_slacks)
    for (const StartSlackIndex& at : P.start_slacks)
      if (at.interval == to.interval + shift && at.leg == to.leg && at.axis == to.axis) {
        from[static_cast<std::size_t>(to.plus)] = at.plus;
        from[static_cast<std::size_t>(to.minus)] = at.minus;
      }
  return from;
}

}  // namespace

std::vector<RowTag> rowTags(const Problem& problem, std::map<std::string, int>& names) {
  std::vector<RowTag> tags;
  tags.reserve(static_cast<std::size_t>(problem.constraintCount()));
  for (const auto& block : problem.constraintBlocks()) {
    std::string kind;
    for (char c : block->name())
      if (c < '0' || c > '9') kind += c;
    for (int r = 0; r < block->rows(); ++r) {
      const RowMeaning m = block->describeRow(r);
      const int name = names.emplace(kind + '\n' + m.what, static_cast<int>(names.size())).first->second;
      tags.push_back({name, m.leg, m.interval, m.knot, m.variable});
    }
  }
  return tags;
}

Eigen::VectorXd shiftedStart(const PlanningProblem& previous, int previous_first, const Eigen::VectorXd& x,
                             const PlanningProblem& next, int next_first) {
  Eigen::VectorXd guess = next.problem.initialGuess();
  const std::vector<int> from =
      shiftedVariables(previous.layout, next.layout, next_first - previous_first, next.problem.variableCount());
  for (std::size_t j = 0; j < from.size(); ++j)
    if (from[j] >= 0) guess[static_cast<Eigen::Index>(j)] = x[from[j]];
  return guess;
}

ShiftMap shiftMap(const PlanningProblem& previous, const std::vector<RowTag>& previous_rows,
                  const PlanningProblem& next, const std::vector<RowTag>& next_rows, int shift) {
  ShiftMap map;
  map.variables = shiftedVariables(previous.layout, next.layout, shift, next.problem.variableCount());
  // A row's tag in the previous window's time, its variable the previous window's.
  const auto shifted = [](RowTag tag, int by, int variable) {
    if (tag[2] >= 0) tag[2] += by;
    if (tag[3] >= 0) tag[3] += by;
    tag[4] = variable;
    return tag;
  };
  std::map<RowTag, int> rows;
  for (std::size_t r = 0; r < previous_rows.size(); ++r) rows.emplace(previous_rows[r], static_cast<int>(r));
  map.rows.assign(next_rows.size(), -1);
  for (std::size_t r = 0; r < next_rows.size(); ++r) {
    const RowTag& tag = next_rows[r];
    const int variable = tag[4] < 0 ? -1 : map.variables[static_cast<std::size_t>(tag[4])];
    if (tag[4] >= 0 && variable < 0) continue;  // a variable the previous window does not have
    const auto match = rows.find(shifted(tag, shift, variable));
    if (match != rows.end()) map.rows[r] = match->second;
  }
  return map;
}

StartPoint shiftedPoint(const ShiftMap& map, const SolverResult& result, const Problem& next, double least_barrier) {
  const int n = next.variableCount(), m = next.constraintCount();
  const auto from = [&map](int j) { return map.variables[static_cast<std::size_t>(j)]; };
  StartPoint start;
  start.x = next.initialGuess();
  for (int j = 0; j < n; ++j)
    if (from(j) >= 0) start.x[j] = result.x[from(j)];
  if (result.row_multipliers.size() == 0) return start;

  start.barrier = std::max(result.barrier, least_barrier);
  start.lower_multipliers = Eigen::VectorXd::Zero(n);
  start.upper_multipliers = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd &lower = next.variableLower(), &upper = next.variableUpper();
  for (int j = 0; j < n; ++j) {
    if (std::isfinite(lower[j]))
      start.lower_multipliers[j] = from(j) >= 0 ? result.lower_multipliers[from(j)]
                                                : start.barrier / std::max(start.x[j] - lower[j], 1e-8);
    if (std::isfinite(upper[j]))
      start.upper_multipliers[j] = from(j) >= 0 ? result.upper_multipliers[from(j)]
                                                : start.barrier / std::max(upper[j] - start.x[j], 1e-8);
  }
  start.row_multipliers = Eigen::VectorXd::Zero(m);
  for (int r = 0; r < m; ++r)
    if (map.rows[static_cast<std::size_t>(r)] >= 0)
      start.row_multipliers[r] = result.row_multipliers[map.rows[static_cast<std::size_t>(r)]];
  return start;
}

StartPoint shiftedPoint(const PlanningProblem& previous, int previous_first, const SolverResult& result,
                        const std::vector<RowTag>& previous_rows, const PlanningProblem& next, int next_first,
                        const std::vector<RowTag>& next_rows, double least_barrier) {
  if (result.row_multipliers.size() != previous.problem.constraintCount())
    return {shiftedStart(previous, previous_first, result.x, next, next_first), {}, {}, {}, 0.0};
  return shiftedPoint(shiftMap(previous, previous_rows, next, next_rows, next_first - previous_first), result,
                      next.problem, least_barrier);
}

Replanner::Replanner(std::shared_ptr<const Scenario> plan, const ReplanSettings& settings,
                     const SolverOptions& options)
    : plan_(std::move(plan)), settings_(settings), options_(options), solver_(makeSolver(options.name)) {
  if (plan_->planner.enabled) throw std::invalid_argument("replanning needs planner.enabled: false");
  const double horizon = horizonOf(*plan_, settings_);
  const std::string fault = horizonFault(*plan_, horizon);
  if (!fault.empty()) throw std::invalid_argument("horizon " + quantityText(horizon) + ": " + fault);
  // At most the plan's intervals: the conversion cannot overflow.
  window_intervals_ = std::max(1, static_cast<int>(std::floor(horizon / plan_->gait.dt + 1e-9)));
  // 0 leaves the solver options' own; anything else replaces it, and the
  // options' validation judges it.
  if (settings_.max_iterations != 0) options_.max_iterations = settings_.max_iterations;
  if (settings_.tolerance != 0.0) options_.tolerance = settings_.tolerance;
  // A tick starts from the last solve shifted, all but optimal: kleg-ipm
  // pushes it barely inside its bounds and takes no centrality correctors,
  // unless the scenario says otherwise.
  for (const TickSetting& setting : kTickSettings) {
    const auto given = std::find_if(options_.backend_settings.begin(), options_.backend_settings.end(),
                                    [&setting](const BackendSetting& s) { return s.key == setting.key; });
    if (options_.name == "kleg-ipm" && given == options_.backend_settings.end())
      options_.backend_settings.push_back({"ipm", setting.key, setting.value, "", 0});
  }
  if (const std::string invalid = options_.validate(); !invalid.empty())
    throw std::invalid_argument("replanning: " + invalid);
}

bool Replanner::inContact(int interval, int leg) const {
  double end = 0.0;
  for (const auto& phase : plan_->gait.phases) {
    end += phase->duration();
    if (end > (interval + 0.5) * plan_->gait.dt) {
      const std::vector<int> legs = phase->contactLegs(plan_->robot.legCount());
      return std::find(legs.begin(), legs.end(), leg) != legs.end();
    }
  }
  return false;
}

void Replanner::checkArguments(int first, const BodyState& state,
                               const std::map<int, Eigen::Vector3d>& stance_feet) const {
  const int first0 = firstInterval(*plan_), N = plan_->gait.intervalCount();
  if (first < first0 || first >= N)
    throw std::out_of_range("first " + std::to_string(first) +
                                ": the window must start on an interval of the plan, " + std::to_string(first0) +
                                ".." + std::to_string(N - 1));
  const std::pair<const char*, const Eigen::Vector3d*> parts[] = {
      {"com", &state.com}, {"lin_mom", &state.lin_mom}, {"ang_mom", &state.ang_mom},
      {"orientation", &state.orientation}};
  for (const auto& [name, value] : parts)
    if (!value->allFinite())
      throw std::invalid_argument(std::string("state.") + name + " " + vectorText(*value) + ": must be finite");
  const int K = plan_->robot.legCount();
  for (const auto& [leg, foot] : stance_feet) {
    const std::string which = "stance foot of leg " + std::to_string(leg);
    if (leg < 0 || leg >= K)
      throw std::invalid_argument(which + ": the robot's legs are 0.." + std::to_string(K - 1));
    const std::string& name = plan_->robot.legs[static_cast<std::size_t>(leg)].name;
    if (!foot.allFinite())
      throw std::invalid_argument(which + " (" + name + ") " + vectorText(foot) + ": must be finite");
    if (!inContact(first, leg))
      throw std::invalid_argument(which + " (" + name + "): the leg is not in contact on interval " +
                                  std::to_string(first));
  }
}

Replanner::~Replanner() = default;

const ShiftMap& Replanner::shiftMapOf(const PlanningProblem& previous, const PlanningProblem& next, int shift) {
  ShiftMap& map = shift_maps_[{&previous, &next, shift}];
  if (map.variables.empty()) map = shiftMap(previous, tagsOf(previous), next, tagsOf(next), shift);
  return map;
}

const std::vector<RowTag>& Replanner::tagsOf(const PlanningProblem& problem) {
  std::vector<RowTag>& tags = row_tags_[&problem];
  if (tags.empty()) tags = rowTags(problem.problem, row_names_);
  return tags;
}

std::shared_ptr<Scenario> Replanner::windowOf(int first, const BodyState& state,
                                              const std::map<int, Eigen::Vector3d>& stance_feet) const {
  const double dt = plan_->gait.dt;
  auto window = std::make_shared<Scenario>(*plan_);
  window->task.start_time = first * dt;
  window->task.end_time = std::min(first + window_intervals_, plan_->gait.intervalCount()) * dt;
  window->task.start_state.com = state.com;
  window->task.start_state.lin_mom = state.lin_mom;
  window->task.start_state.ang_mom = state.ang_mom;
  if (plan_->model == Model::rigid_body) window->task.start_state.orientation = state.orientation;
  window->task.stance_feet = stance_feet;
  window->task.elastic_start = settings_.elastic_start;
  window->solver.warm_start.clear();
  return window;
}

namespace {

std::vector<int> legsOf(const std::map<int, Eigen::Vector3d>& stance_feet) {
  std::vector<int> legs;
  for (const auto& [leg, foot] : stance_feet) legs.push_back(leg);
  return legs;
}

/// −1, 0 or 1 as the legs `legs` come before, with or after the keys of `feet`.
int compareLegs(const std::vector<int>& legs, const std::map<int, Eigen::Vector3d>& feet) {
  auto foot = feet.begin();
  for (int leg : legs) {
    if (foot == feet.end() || leg > foot->first) return 1;
    if (leg < foot->first) return -1;
    ++foot;
  }
  return foot == feet.end() ? 0 : -1;
}

}  // namespace

bool Replanner::PreparedOrder::operator()(const PreparedKey& a, const TickKey& b) const {
  return a.first != b.first ? a.first < b.first : compareLegs(a.second, *b.stance_feet) < 0;
}

bool Replanner::PreparedOrder::operator()(const TickKey& a, const PreparedKey& b) const {
  return a.first != b.first ? a.first < b.first : compareLegs(b.second, *a.stance_feet) > 0;
}

Replanner::Shape& Replanner::tickShape(int first, const std::map<int, Eigen::Vector3d>& stance_feet,
                                       const std::shared_ptr<Scenario>& window, bool& assembled) {
  const auto prepared = prepared_shapes_.find(TickKey{first, &stance_feet});
  if (prepared == prepared_shapes_.end()) return shapeOf(windowShape(*window), window, assembled);
  assembled = false;
  updateSameShapeWindow(*prepared->second->problem, window);
  return *prepared->second;
}

Replanner::Shape& Replanner::shapeOf(const std::string& key, const std::shared_ptr<Scenario>& window,
                                     bool& assembled) {
  Shape& shape = shapes_[key];
  assembled = !shape.problem;
  if (shape.problem) {
    updateSameShapeWindow(*shape.problem, window);
  } else {
    try {
      shape.problem = std::make_shared<PlanningProblem>(assemble(window));
    } catch (...) {
      shapes_.erase(key);
      throw;
    }
    shape.workspace = solver_->prepare(shape.problem->problem);
  }
  return shape;
}

void Replanner::prepare(int first, const BodyState& state, const std::map<int, Eigen::Vector3d>& stance_feet) {
  checkArguments(first, state, stance_feet);
  const std::shared_ptr<Scenario> window = windowOf(first, state, stance_feet);
  const std::string key = windowShape(*window);
  bool assembled = false;
  Shape& shape = shapeOf(key, window, assembled);
  prepared_shapes_[{first, legsOf(stance_feet)}] = &shape;
  if (settings_.warm_start && settings_.warm_multipliers && solver_->takesMultipliers() && last_prepared_)
    (void)shiftMapOf(*last_prepared_, *shape.problem, first - last_prepared_first_);
  last_prepared_ = shape.problem.get();
  last_prepared_first_ = first;
}

WindowSolve Replanner::solve(int first, const BodyState& state, const std::map<int, Eigen::Vector3d>& stance_feet) {
  checkArguments(first, state, stance_feet);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = threadSeconds();
  WindowSolve tick;
  tick.first = first;
  const std::shared_ptr<Scenario> window = windowOf(first, state, stance_feet);
  Shape& shape = tickShape(first, stance_feet, window, tick.assembled);
  const std::shared_ptr<PlanningProblem>& problem = shape.problem;
  StartPoint point;
  point.x = problem->problem.initialGuess();
  if (settings_.warm_start && previous_) {
    const SolverResult& last = previous_->result;
    if (settings_.warm_multipliers && solver_->takesMultipliers() &&
        last.row_multipliers.size() == previous_->problem->problem.constraintCount())
      point = shiftedPoint(shiftMapOf(*previous_->problem, *problem, first - previous_->first), last,
                           problem->problem, settings_.warm_barrier);
    else
      point.x = shiftedStart(*previous_->problem, previous_->first, previous_->result.x, *problem, first);
    tick.warm = true;
    tick.warm_multipliers = point.hasMultipliers();
  }
  tick.problem = problem;
  tick.setup_seconds = secondsSince(start);
  tick.result = solver_->solvePrepared(problem->problem, options_, point, shape.workspace.get());
  tick.cpu_seconds = threadSeconds() - cpu_start;
  tick.start_slack = startSlackOf(problem->layout, tick.result.x, options_.tolerance);
  if (tick.result.usable()) previous_ = tick;
  return tick;
}

}  // namespace kleg
