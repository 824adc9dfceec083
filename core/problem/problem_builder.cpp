#include "kleg/core/problem/problem_builder.h"
#include "kleg/core/problem/elastic_start.h"
#include "kleg/core/problem/stage_map_of_layout.h"
#include "kleg/core/problem/swing_multipliers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "kleg/core/blocks/com_corridor_constraint.h"
#include "kleg/core/blocks/duration_sum_constraint.h"
#include "kleg/core/blocks/fixed_value_constraint.h"
#include "kleg/core/blocks/foothold_region_constraint.h"
#include "kleg/core/blocks/stone_region_constraint.h"
#include "kleg/core/blocks/body_reachability_constraint.h"
#include "kleg/core/blocks/orientation_dynamics_constraint.h"
#include "kleg/core/blocks/reachability_constraint.h"
#include "kleg/core/blocks/swing_clearance_constraint.h"
#include "kleg/core/blocks/swing_smoothness_cost.h"
#include "kleg/core/blocks/terrain_contact_constraint.h"
#include "kleg/core/blocks/tracking_costs.h"
#include "kleg/core/model/nominal_foothold.h"
#include "kleg/core/model/phase.h"
#include "kleg/core/model/rotation.h"
#include "kleg/core/nlp/elastic_constraint.h"
#include "kleg/core/terrain/swing_terrain.h"
#include "kleg/core/terrain_pass/swing_guess.h"
#include "kleg/core/terrain_pass/terrain_pass.h"

namespace kleg {
namespace {

/// How far beyond its guessed knots and its reach box's half-diagonal an
/// optimized swing's h̄ is built [m]; past it h̄ continues its border's values.
constexpr double kSwingRegionMargin = 0.02;

/// The radius of leg λ's foot: derived from a URDF robot, 0 for one written by hand [m].
double footRadius(const Scenario& s, int leg) {
  if (!s.derived_robot) return 0.0;
  return s.derived_robot->legs[static_cast<std::size_t>(leg)].foot_radius;
}

Eigen::Vector3d externalForceOn(const Environment& env, double t_mid) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const ExternalPush& push : env.external_forces)
    if (push.actsAt(t_mid)) total += push.force;
  return total;
}

/// The entry for index i of a per-run or per-knot list of the seed, if any.
template <class T>
const T* entry(const std::vector<std::optional<T>>& list, std::size_t i) {
  return i < list.size() && list[i] ? &*list[i] : nullptr;
}

}  // namespace

Window planWindow(const Scenario& s) {
  const int N = s.gait.intervalCount();
  Window window;
  window.first = std::clamp(static_cast<int>(std::lround(s.task.start_time / s.gait.dt)), 0, N);
  window.end = N;
  if (s.task.end_time < kInfinity)
    window.end = std::clamp(static_cast<int>(std::lround(s.task.end_time / s.gait.dt)), window.first, N);
  window.reaches_end = window.end == N;
  return window;
}

KnotReference sampleReference(const Scenario& s, const Window& window, const ReferencePath& path) {
  KnotReference reference;
  const double dt = s.gait.dt;
  const int N = window.end - window.first;
  const double t0 = window.first * dt;
  const bool rigid = s.model == Model::rigid_body;
  for (int i = 0; i <= N; ++i) {
    const double t = t0 + i * dt;
    const double yaw = path.yaw(t);
    reference.com.push_back(path.position(t));
    reference.lin_mom.push_back(s.robot.mass * path.velocity(t));
    reference.yaw.push_back(yaw);
    if (!rigid) {
      reference.ang_mom.push_back(Eigen::Vector3d::Zero());
      continue;
    }
    // The momentum of the body turning with the reference heading.
    const Eigen::Matrix3d Rz = yawRotation(yaw);
    reference.ang_mom.push_back(Rz * *s.robot.inertia * Rz.transpose() * Eigen::Vector3d(0.0, 0.0, path.yawRate(t)));
    reference.orientation.push_back(Eigen::Vector3d(0.0, 0.0, yaw));
  }
  for (int i = 0; i < N; ++i)
    reference.external_force.push_back(externalForceOn(s.environment, t0 + (i + 0.5) * dt));
  return reference;
}

std::vector<Eigen::Vector3d> windowFootholds(const Scenario& s, const ContactSchedule& full,
                                             const ContactSchedule& schedule, const ReferencePath& path,
                                             const Window& window) {
  std::vector<Eigen::Vector3d> footholds;
  for (const ContactRun& run : schedule.runs()) {
    const ContactRun& whole = full.runs()[static_cast<std::size_t>(full.runAt(run.first + window.first, run.leg))];
    Eigen::Vector3d desired =
        nominalFoothold(path, whole, s.gait.dt, s.robot.legs[static_cast<std::size_t>(run.leg)].nominal);
    desired.z() = s.environment.terrain->height(desired.x(), desired.y());
    // Where a stance foot is given, the plan starts there.
    const auto foot = s.task.stance_feet.find(run.leg);
    if (run.first == 0 && foot != s.task.stance_feet.end()) desired = foot->second;
    footholds.push_back(desired);
  }
  return footholds;
}

FixedValues startValues(const Scenario& s, const Layout& layout) {
  FixedValues fixed;
  // Rest at c_start unless task.start_state says otherwise.
  const StartState& given = s.task.start_state;
  const Eigen::Vector3d start = given.com.value_or(s.startCom());
  const Eigen::Vector3d lin_mom = given.lin_mom.value_or(Eigen::Vector3d::Zero());
  const Eigen::Vector3d ang_mom = given.ang_mom.value_or(Eigen::Vector3d::Zero());
  const Eigen::Vector3d orientation = given.orientation.value_or(Eigen::Vector3d(0.0, 0.0, s.task.start_yaw));
  for (int a = 0; a < 3; ++a) fixed.add(layout.comIndex(0) + a, start[a]);
  for (int a = 0; a < 3; ++a) fixed.add(layout.linMomIndex(0) + a, lin_mom[a]);
  if (layout.hasAngularMomentum())
    for (int a = 0; a < 3; ++a) fixed.add(layout.angMomIndex(0) + a, ang_mom[a]);
  if (layout.hasOrientation())
    for (int a = 0; a < 3; ++a) fixed.add(layout.orientationIndex(0) + a, orientation[a]);
  return fixed;
}

FixedValues stanceValues(const Scenario& s, const Layout& layout) {
  // A foot already on the ground stays where it is: x and y fixed, z from
  // the terrain contact row.
  FixedValues fixed;
  for (const auto& [leg, foot] : s.task.stance_feet) {
    if (layout.interval_count == 0 || !layout.schedule->inContact(0, leg)) continue;
    const int index = layout.footholdIndex(0, leg);
    fixed.add(index + 0, foot.x());
    fixed.add(index + 1, foot.y());
  }
  return fixed;
}

Seed straightLineSeed(const Scenario& scenario) {
  Seed seed;
  seed.path = std::make_shared<MinimumJerkPath>(scenario.startCom(), scenario.goalCom(),
                                                scenario.gait.duration(), scenario.task.start_yaw, scenario.task.yaw);
  return seed;
}

ProblemBuilder::ProblemBuilder(std::shared_ptr<const Scenario> scenario, std::vector<PhaseSpan> spans,
                               std::shared_ptr<const ContactSchedule> schedule, const Seed& seed)
    : scenario_(std::move(scenario)) {
  const Scenario& s = *scenario_;
  const int K = s.robot.legCount();
  const Window window = planWindow(s);
  const int N = window.end - window.first;
  layout_.dt = s.gait.dt;
  layout_.leg_count = K;
  layout_.interval_count = N;
  layout_.knot_count = N + 1;
  layout_.spans = std::move(spans);
  layout_.schedule = std::move(schedule);
  if (layout_.schedule->legCount() != K || layout_.schedule->intervalCount() != N)
    throw std::logic_error("the contact schedule is not the scenario's");
  // The references of the whole plan, at absolute time t_0 + iΔt.
  const std::size_t runs = layout_.schedule->runs().size();
  if ((!seed.footholds.empty() && seed.footholds.size() != runs) ||
      (!seed.foothold_regions.empty() && seed.foothold_regions.size() != runs) ||
      (!seed.corridor.empty() && seed.corridor.size() != static_cast<std::size_t>(N + 1)))
    throw std::logic_error("the seed was made for another contact schedule or horizon");
  layout_.force.assign(static_cast<std::size_t>(N * K), -1);

  reference_ = sampleReference(s, window, *seed.path);

  addStates();
  addDurations();
  addFootholds(seed);
  addSwings(seed);
  addBoundaryConditions();
  addMomentumCost();
  addOrientation();
}

int ProblemBuilder::addVariables(const std::string& name, const Eigen::VectorXd& initial, int element_size) {
  const Eigen::VectorXd inf = Eigen::VectorXd::Constant(initial.size(), kInfinity);
  return addVariables(name, initial, -inf, inf, element_size);
}

int ProblemBuilder::addVariables(const std::string& name, const Eigen::VectorXd& initial,
                                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, int element_size) {
  VariableBlock block;
  block.name = name;
  block.offset = variable_count_;
  block.size = static_cast<int>(initial.size());
  block.element_size = element_size;
  block.initial = initial;
  block.lower = lower;
  block.upper = upper;
  variable_count_ += block.size;
  variables_.push_back(std::move(block));
  return variables_.back().offset;
}

void ProblemBuilder::setForceIndex(int interval, int leg, int index) {
  if (!layout_.schedule->inContact(interval, leg))
    throw std::logic_error("a force for leg " + std::to_string(leg) + " off contact on interval " +
                           std::to_string(interval));
  layout_.force[static_cast<std::size_t>(interval * layout_.leg_count + leg)] = index;
}

void ProblemBuilder::addConstraint(std::unique_ptr<ConstraintBlock> block) {
  constraints_.push_back(std::move(block));
  layout_.constraint_phase.push_back(contributing_phase_);
}

void ProblemBuilder::addCost(QuadraticCost cost) { costs_.push_back(std::move(cost)); }

void ProblemBuilder::addStates() {
  const int knots = layout_.knot_count;
  Eigen::VectorXd com(3 * knots), lin(3 * knots);
  for (int i = 0; i < knots; ++i) {
    com.segment<3>(3 * i) = reference_.com[static_cast<std::size_t>(i)];
    lin.segment<3>(3 * i) = reference_.lin_mom[static_cast<std::size_t>(i)];
  }
  layout_.com = addVariables("com", com, 3);
  layout_.lin_mom = addVariables("lin_mom", lin, 3);
  const Model model = scenario_->model;
  layout_.ang_mom = model == Model::point_mass ? -1 : addVariables("ang_mom", Eigen::VectorXd::Zero(3 * knots), 3);
  if (model != Model::rigid_body) return;
  Eigen::VectorXd orientation(3 * knots);
  for (int i = 0; i < knots; ++i) orientation.segment<3>(3 * i) = reference_.orientation[static_cast<std::size_t>(i)];
  layout_.orientation = addVariables("orientation", orientation, 3);
}

void ProblemBuilder::addDurations() {
  const Gait& gait = scenario_->gait;
  if (!gait.optimizesDurations()) return;
  const Window window = planWindow(*scenario_);
  if (window.first > 0 || !window.reaches_end)
    throw std::invalid_argument("optimized phase durations need the whole horizon, not a window of it");
  // The solve starts from the written durations d_p⁰ = n_p Δt.
  const int phases = static_cast<int>(layout_.spans.size());
  Eigen::VectorXd initial(phases), lower(phases), upper(phases);
  for (int p = 0; p < phases; ++p) {
    const PhaseSpan& span = layout_.spans[static_cast<std::size_t>(p)];
    const DurationBounds& bounds = gait.duration_bounds[static_cast<std::size_t>(span.index)];
    initial[p] = gait.phases[static_cast<std::size_t>(span.index)]->duration();
    lower[p] = bounds.min;
    upper[p] = bounds.max;
  }
  // Each duration is an element of its own: a phase's rows touch only its d_p.
  layout_.duration = addVariables("durations", initial, lower, upper, 1);
  addConstraint(std::make_unique<DurationSumConstraint>(layout_.duration, phases, gait.duration()));
}

void ProblemBuilder::addFootholds(const Seed& seed) {
  const Scenario& s = *scenario_;
  const Terrain& terrain = *s.environment.terrain;
  std::vector<int> per_leg(static_cast<std::size_t>(layout_.leg_count), 0);
  const auto& runs = layout_.schedule->runs();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const ContactRun& run = runs[r];
    Eigen::Vector3d desired;
    if (const Eigen::Vector3d* snapped = entry(seed.footholds, r)) {
      desired = *snapped;
    } else {
      // S_d on the terrain.
      desired = nominalFoothold(*seed.path, run, layout_.dt, s.robot.legs[static_cast<std::size_t>(run.leg)].nominal);
      desired.z() = terrain.height(desired.x(), desired.y());
    }
    reference_.footholds.push_back(desired);
    const std::string name = "foothold " + s.robot.legs[static_cast<std::size_t>(run.leg)].name + " #" +
                             std::to_string(per_leg[static_cast<std::size_t>(run.leg)]++);
    layout_.foothold.push_back(addVariables(name, desired));
  }
  if (!layout_.foothold.empty())
    addConstraint(std::make_unique<TerrainContactConstraint>(layout_.foothold, s.environment.terrain));
}

bool swingTerrainIsLocal(const Scenario& s) { return s.environment.terrain->type() != "flat"; }

std::vector<SwingStart> swingStarts(const Scenario& s, const Layout& layout, const KnotReference& reference,
                                    const Seed& seed) {
  std::vector<SwingStart> starts(layout.air_runs.size(), SwingStart{{}, heightFieldOf(s.environment.terrain)});
  for (std::size_t r = 0; r < layout.air_runs.size(); ++r) {
    const AirRun& run = layout.air_runs[r];
    if (!run.hasVariables()) continue;
    const Leg& leg = s.robot.legs[static_cast<std::size_t>(run.leg)];
    // A free end hangs over the foothold of the other end, or, for a leg
    // never down, over its nominal place at the middle of the run.
    Eigen::Vector3d lift, touch;
    if (run.lift < 0 && run.touch < 0) {
      lift = nominalFoothold(*seed.path, ContactRun{run.leg, run.first, run.last}, layout.dt, leg.nominal);
      lift.z() = s.environment.terrain->height(lift.x(), lift.y());
      touch = lift;
    } else {
      lift = reference.footholds[static_cast<std::size_t>(run.lift >= 0 ? run.lift : run.touch)];
      touch = reference.footholds[static_cast<std::size_t>(run.touch >= 0 ? run.touch : run.lift)];
    }
    const double foot_radius = footRadius(s, run.leg);
    // A free end beside a foothold is free in the guess too: its height is
    // the profile's, not the foothold's.
    const bool both_free = run.lift < 0 && run.touch < 0;
    SwingGuessRequest request{run.lift >= 0 || both_free ? std::optional(lift) : std::nullopt,
                              run.touch >= 0 || both_free ? std::optional(touch) : std::nullopt,
                              run.intervalCount(), s.robot.swing_clearance, foot_radius, {}, {}};
    // The reach box's heights around the guessed CoM (z is not turned by ψ).
    for (int j = run.first; j <= run.last + 1; ++j) {
      const double c = reference.com[static_cast<std::size_t>(j)].z() + leg.nominal.z();
      request.lowest.push_back(c - leg.range.z());
      request.highest.push_back(c + leg.range.z());
    }
    const SwingGuess guess = swingGuess(*s.environment.terrain, request);
    // The run's clearance rows measure P against h̄ of the guess's disc, over
    // the guessed knots widened by the reach box's half-diagonal. On flat
    // ground h̄ is h.
    if (swingTerrainIsLocal(s)) {
      Eigen::AlignedBox2d region;
      for (const Eigen::Vector3d& p : guess.knots) region.extend(p.head<2>());
      const double slack = leg.range.head<2>().norm() + kSwingRegionMargin;
      region.extend(Eigen::Vector2d(region.min().array() - slack));
      region.extend(Eigen::Vector2d(region.max().array() + slack));
      starts[r].field = heightFieldOf(std::make_shared<const SwingTerrain>(*s.environment.terrain, guess.radius, region));
    }
    const int first = run.firstVariableKnot(), last = run.lastVariableKnot();
    starts[r].initial.resize(3 * (last + 1 - first));
    for (int j = first; j <= last; ++j)
      starts[r].initial.segment<3>(3 * (j - first)) = guess.knots[static_cast<std::size_t>(j - run.first)];
  }
  return starts;
}

void ProblemBuilder::addSwings(const Seed& seed) {
  const Scenario& s = *scenario_;
  if (!s.robot.optimizesSwings()) return;
  const int K = layout_.leg_count;
  layout_.air_runs = airRuns(*layout_.schedule);
  layout_.swing.assign(static_cast<std::size_t>(layout_.knot_count * K), -1);
  std::vector<int> per_leg(static_cast<std::size_t>(K), 0);
  const std::vector<SwingStart> starts = swingStarts(s, layout_, reference_, seed);
  swing_fields_.clear();
  for (std::size_t r = 0; r < layout_.air_runs.size(); ++r) {
    const AirRun& run = layout_.air_runs[r];
    swing_fields_.push_back(starts[r].field);
    if (!run.hasVariables()) continue;
    const Leg& leg = s.robot.legs[static_cast<std::size_t>(run.leg)];
    const int offset = addVariables("swing " + leg.name + " #" + std::to_string(per_leg[static_cast<std::size_t>(run.leg)]++),
                                    starts[r].initial, 3);
    for (int j = run.firstVariableKnot(); j <= run.lastVariableKnot(); ++j)
      layout_.swing[static_cast<std::size_t>(j * K + run.leg)] = offset + 3 * (j - run.firstVariableKnot());
  }
}

void ProblemBuilder::addSwingBlocks() {
  const Scenario& s = *scenario_;
  if (!s.robot.optimizesSwings()) return;
  // The box turns as the stance feet's does: with θ where it is a variable.
  std::vector<KnotFeet> feet = airFeet(layout_);
  if (!feet.empty()) {
    if (layout_.hasOrientation())
      addConstraint(std::make_unique<BodyReachabilityConstraint>(layout_, s.robot.legs, std::move(feet)));
    else
      addConstraint(std::make_unique<ReachabilityConstraint>(layout_, reference_, s.robot.legs, std::move(feet)));
  }
  // Each run is measured against its swing terrain h̄ (addSwings).
  auto clearance = std::make_unique<SwingClearanceConstraint>(layout_, s.robot.swing_clearance, swing_fields_);
  if (clearance->rows() > 0) addConstraint(std::move(clearance));
  QuadraticCost smoothness = swingSmoothnessCost(layout_, s.weights.swing);
  if (smoothness.residualCount() > 0) addCost(std::move(smoothness));
}

void ProblemBuilder::addFootholdRegions(const Seed& seed) {
  std::vector<int> footholds;
  std::vector<GroundBox> regions;
  for (std::size_t r = 0; r < layout_.foothold.size(); ++r) {
    if (const GroundBox* box = entry(seed.foothold_regions, r)) {
      footholds.push_back(layout_.foothold[r]);
      regions.push_back(*box);
    }
  }
  if (!footholds.empty()) addConstraint(std::make_unique<FootholdRegionConstraint>(footholds, regions));
}

void ProblemBuilder::addStoneRegions(const Seed& seed) {
  std::vector<int> footholds;
  std::vector<Stone> stones;
  for (std::size_t r = 0; r < layout_.foothold.size(); ++r) {
    if (const Stone* stone = entry(seed.stones, r)) {
      footholds.push_back(layout_.foothold[r]);
      stones.push_back(*stone);
    }
  }
  if (!footholds.empty())
    addConstraint(std::make_unique<StoneRegionConstraint>(footholds, stones, scenario_->planner.stone_margin));
}

void ProblemBuilder::addCorridor(const Seed& seed) {
  std::vector<int> com;
  std::vector<Eigen::Vector2d> centers;
  std::vector<double> radii;
  for (int i = 0; i < layout_.knot_count; ++i) {
    if (const CorridorDisc* disc = entry(seed.corridor, static_cast<std::size_t>(i))) {
      com.push_back(layout_.comIndex(i));
      centers.push_back(disc->center);
      radii.push_back(disc->radius);
    }
  }
  if (!com.empty()) addConstraint(std::make_unique<ComCorridorConstraint>(com, centers, radii));
}

void ProblemBuilder::addBoundaryConditions() {
  const Scenario& s = *scenario_;
  const int N = layout_.interval_count;
  const FixedValues start = startValues(s, layout_);
  addConstraint(std::make_unique<FixedValueConstraint>("initial state", start.indices, start.values));
  const FixedValues stance = stanceValues(s, layout_);
  if (!stance.indices.empty())
    addConstraint(std::make_unique<FixedValueConstraint>("stance feet", stance.indices, stance.values));

  std::vector<int> indices;
  std::vector<double> values;
  const auto fix = [&](int index, double value) {
    indices.push_back(index);
    values.push_back(value);
  };
  if (!planWindow(s).reaches_end) return;  // a receding window ends free
  if (s.task.final_com_xy) {
    fix(layout_.comIndex(N) + 0, s.task.goal.x());
    fix(layout_.comIndex(N) + 1, s.task.goal.y());
  }
  if (s.task.final_rest) {
    for (int a = 0; a < 3; ++a) fix(layout_.linMomIndex(N) + a, 0.0);
    if (layout_.hasAngularMomentum())
      for (int a = 0; a < 3; ++a) fix(layout_.angMomIndex(N) + a, 0.0);
    // θ_N^ψ = ψ_goal; roll and pitch are free at the end.
    if (layout_.hasOrientation()) fix(layout_.orientationIndex(N) + 2, s.task.yaw);
  }
  if (!indices.empty()) addConstraint(std::make_unique<FixedValueConstraint>("final state", indices, values));
}

void ProblemBuilder::addStartSlacks() {
  const Scenario& s = *scenario_;
  // A box that turns with the reference heading alone cannot be pitched
  // away from a held foot: those windows keep their rows hard.
  if (!s.task.elastic_start || !layout_.hasOrientation() || layout_.interval_count == 0) return;
  // The last interval of the contact run each held foot starts.
  std::map<int, int> held_until;
  for (const auto& [leg, foot] : s.task.stance_feet) {
    const int run = layout_.schedule->runAt(0, leg);
    if (run >= 0) held_until[leg] = layout_.schedule->runs()[static_cast<std::size_t>(run)].last;
  }
  struct SoftRow {
    std::size_t block;
    int row;
  };
  std::vector<SoftRow> rows;
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    const ConstraintBlock& block = *constraints_[b];
    if (block.name() != kReachBlock) continue;
    for (int r = 0; r < block.rows(); ++r) {
      const RowMeaning meaning = block.describeRow(r);
      const auto held = held_until.find(meaning.leg);
      if (held == held_until.end() || meaning.interval > held->second) continue;
      rows.push_back({b, r});
      // Three rows per foot, x, y, z of its box.
      layout_.start_slacks.push_back({-1, -1, meaning.interval, meaning.leg, r % 3});
    }
  }
  if (rows.empty()) return;
  const int pairs = static_cast<int>(rows.size());
  const int offset = addVariables("start slack", Eigen::VectorXd::Zero(2 * pairs), Eigen::VectorXd::Zero(2 * pairs),
                                  Eigen::VectorXd::Constant(2 * pairs, kInfinity), 2);
  std::map<std::size_t, std::pair<std::vector<int>, std::vector<int>>> slacks;  // per block: s⁺, s⁻ of each row
  for (int k = 0; k < pairs; ++k) {
    StartSlackIndex& pair = layout_.start_slacks[static_cast<std::size_t>(k)];
    pair.plus = offset + 2 * k;
    pair.minus = offset + 2 * k + 1;
    const SoftRow& row = rows[static_cast<std::size_t>(k)];
    auto& [plus, minus] = slacks[row.block];
    if (plus.empty()) {
      plus.assign(static_cast<std::size_t>(constraints_[row.block]->rows()), -1);
      minus = plus;
    }
    plus[static_cast<std::size_t>(row.row)] = pair.plus;
    minus[static_cast<std::size_t>(row.row)] = pair.minus;
  }
  for (auto& [b, pm] : slacks)
    constraints_[b] = std::make_unique<ElasticConstraint>(std::move(constraints_[b]), std::move(pm.first),
                                                          std::move(pm.second));
}

void ProblemBuilder::addMomentumCost() {
  addCost(linearMomentumCost(layout_, reference_));
  if (layout_.hasAngularMomentum()) addCost(angularMomentumCost(layout_, reference_, scenario_->weights.k));
}

void ProblemBuilder::addOrientation() {
  if (!layout_.hasOrientation()) return;
  // (8) on every interval: the body turns with the momentum it has.
  addConstraint(std::make_unique<OrientationDynamicsConstraint>(layout_, *scenario_->robot.inertia, 0,
                                                                layout_.interval_count));
  addCost(orientationCost(layout_, reference_, scenario_->weights.theta));
}

PlanningProblem ProblemBuilder::finish() {
  for (int i = 0; i < layout_.interval_count; ++i)
    for (int leg = 0; leg < layout_.leg_count; ++leg)
      if (layout_.schedule->inContact(i, leg) && layout_.forceIndex(i, leg) < 0)
        throw std::logic_error("no phase added a force for leg " + std::to_string(leg) + " on interval " +
                               std::to_string(i));
  Problem problem(std::move(variables_), std::move(constraints_), std::move(costs_));
  problem.setStages(stageMapOf(layout_, problem.variableCount()));
  problem.setInitialMultipliers(swingMultipliers(problem, layout_));
  if (!layout_.start_slacks.empty()) {
    Eigen::VectorXd penalty = Eigen::VectorXd::Zero(problem.variableCount());
    for (const StartSlackIndex& pair : layout_.start_slacks)
      penalty[pair.plus] = penalty[pair.minus] = kStartSlackPenalty;
    problem.setLinearCost(penalty);
  }
  return PlanningProblem{scenario_, std::move(layout_), std::move(reference_), std::move(problem), std::nullopt};
}

PlanningProblem ProblemBuilder::assemble(std::shared_ptr<const Scenario> scenario, std::vector<PhaseSpan> spans,
                                         std::shared_ptr<const ContactSchedule> schedule, const Seed& seed) {
  ProblemBuilder builder(std::move(scenario), std::move(spans), std::move(schedule), seed);
  const Gait& gait = builder.scenario().gait;
  for (const PhaseSpan& span : builder.layout_.spans) {
    const Phase& phase = *gait.phases[static_cast<std::size_t>(span.index)];
    try {
      builder.contributing_phase_ = span.index;
      phase.contribute(span, builder);
      builder.contributing_phase_ = -1;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      const auto plugin = gait.type_plugins.find(phase.type());
      throw std::runtime_error("phase " + std::to_string(span.index) + " (type '" + phase.type() + "'" +
                               (plugin == gait.type_plugins.end() ? "" : " of plugin '" + plugin->second + "'") +
                               ") failed to add its blocks: " + e.what());
    }
  }
  builder.addFootholdRegions(seed);
  builder.addStoneRegions(seed);
  builder.addCorridor(seed);
  builder.addSwingBlocks();
  builder.addStartSlacks();
  return builder.finish();
}

std::vector<PlanningProblem> assembleModels(std::shared_ptr<const Scenario> scenario,
                                            const std::vector<Model>& models) {
  // One schedule for the terrain pass and the assembler: the seed's per-run
  // data follows its runs. One pass for every model: they share the path.
  const Scenario& s = *scenario;
  const int K = s.robot.legCount();
  std::vector<PhaseSpan> spans = phaseSpans(s.gait.phases, s.gait.dt, K);
  auto schedule = std::make_shared<const ContactSchedule>(spans, K, s.gait.intervalCount());
  Seed seed = s.planner.enabled ? terrainPassSeed(s, *schedule) : straightLineSeed(s);
  const Window window = planWindow(s);
  if (window.first > 0 || !window.reaches_end) {
    // The phases of [t_0, t_end], and the footholds the whole plan wants.
    const auto full = schedule;
    spans = windowSpans(spans, window);
    schedule = std::make_shared<const ContactSchedule>(spans, K, window.end - window.first);
    seed.footholds.clear();
    for (const Eigen::Vector3d& foot : windowFootholds(s, *full, *schedule, *seed.path, window))
      seed.footholds.emplace_back(foot);
  }
  std::vector<PlanningProblem> problems;
  for (Model model : models) {
    std::shared_ptr<const Scenario> variant = scenario;
    if (model != s.model) {
      auto copy = std::make_shared<Scenario>(s);
      copy->model = model;
      variant = std::move(copy);
    }
    problems.push_back(ProblemBuilder::assemble(std::move(variant), spans, schedule, seed));
    problems.back().terrain_pass = seed.terrain_pass;
  }
  return problems;
}

std::vector<PhaseSpan> windowSpans(const std::vector<PhaseSpan>& spans, const Window& window) {
  std::vector<PhaseSpan> clipped;
  for (PhaseSpan span : spans) {
    span.first_interval = std::max(span.first_interval, window.first) - window.first;
    span.end_interval = std::min(span.end_interval, window.end) - window.first;
    if (span.end_interval > span.first_interval) clipped.push_back(std::move(span));
  }
  return clipped;
}

PlanningProblem assemble(std::shared_ptr<const Scenario> scenario) {
  const Model model = scenario->model;
  return std::move(assembleModels(std::move(scenario), {model}).front());
}

}  // namespace kleg
