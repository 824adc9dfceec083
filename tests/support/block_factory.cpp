#include "support/block_factory.h"

#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <ostream>

#include "kleg/core/blocks/body_reachability_constraint.h"
#include "kleg/core/blocks/centroidal_dynamics_constraint.h"
#include "kleg/core/blocks/com_corridor_constraint.h"
#include "kleg/core/blocks/duration_sum_constraint.h"
#include "kleg/core/blocks/fixed_value_constraint.h"
#include "kleg/core/blocks/foothold_region_constraint.h"
#include "kleg/core/blocks/friction_pyramid_constraint.h"
#include "kleg/core/blocks/stone_region_constraint.h"
#include "kleg/core/diagnosis/upper_bound_rows.h"
#include "kleg/core/nlp/elastic_constraint.h"
#include "kleg/core/blocks/orientation_dynamics_constraint.h"
#include "kleg/core/blocks/reachability_constraint.h"
#include "kleg/core/blocks/swing_clearance_constraint.h"
#include "kleg/core/blocks/swing_smoothness_cost.h"
#include "kleg/core/blocks/terrain_contact_constraint.h"
#include "kleg/core/blocks/tracking_costs.h"
#include "kleg/core/terrain/flat_terrain.h"
#include "kleg/core/terrain/gap_terrain.h"
#include "kleg/core/terrain/heightmap_terrain.h"
#include "kleg/core/terrain/rough_terrain.h"
#include "kleg/core/terrain/slope_terrain.h"
#include "kleg/core/terrain/stairs_terrain.h"
#include "kleg/core/terrain/step_terrain.h"
#include "kleg/core/terrain/stones_terrain.h"
#include "kleg/phases/plugins/apex_height_constraint.h"

namespace kleg::test {

const ConstraintBlock* BlockUnderTest::constraint() const {
  return problem.constraintBlocks().empty() ? nullptr : problem.constraintBlocks().front().get();
}

const QuadraticCost* BlockUnderTest::cost() const {
  return problem.costBlocks().empty() ? nullptr : &problem.costBlocks().front();
}

Eigen::VectorXd BlockUnderTest::randomPoint(std::mt19937& rng) const {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x = problem.initialGuess();
  for (int j = 0; j < x.size(); ++j) x[j] += spread[j] * unit(rng);
  return x;
}

void PrintTo(const BlockVariant& variant, std::ostream* os) { *os << variant.name; }

namespace {

constexpr double kMass = 30.0;             ///< [kg]
constexpr double kGravity = 9.81;          ///< [m/s²]
constexpr double kDt = 0.1;                ///< [s]
constexpr double kMu = 0.6;
constexpr double kMaxNormalForce = 200.0;  ///< [N]
constexpr double kStep = 1e-6;
/// Inside an edge's smoothing band (5 mm) the derivatives are large and change
/// fast, so the differences need a smaller step.
constexpr double kEdgeStep = 1e-7;
constexpr double kEdgeSpread = 0.4 * kEdgeSmoothingWidth;  ///< keeps a foot inside the band [m]
constexpr double kFootSpread = 0.05;                       ///< [m]

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

/// The variables of a test problem in order, each with its start value and
/// the spread of the random points around it.
class Variables {
 public:
  int add(const std::string& name, const VectorXd& initial, const VectorXd& spread) {
    const VectorXd inf = VectorXd::Constant(initial.size(), kInfinity);
    blocks_.push_back({name, count_, static_cast<int>(initial.size()), -inf, inf, initial});
    spread_.insert(spread_.end(), spread.data(), spread.data() + spread.size());
    count_ += static_cast<int>(initial.size());
    return blocks_.back().offset;
  }
  int add(const std::string& name, const VectorXd& initial, double spread) {
    return add(name, initial, VectorXd::Constant(initial.size(), spread));
  }

  BlockUnderTest with(std::unique_ptr<ConstraintBlock> block, double step = kStep) && {
    std::vector<std::unique_ptr<ConstraintBlock>> blocks;
    blocks.push_back(std::move(block));
    return finish(std::move(blocks), {}, step);
  }
  BlockUnderTest with(QuadraticCost cost) && { return finish({}, {std::move(cost)}, kStep); }

 private:
  BlockUnderTest finish(std::vector<std::unique_ptr<ConstraintBlock>> blocks, std::vector<QuadraticCost> costs,
                        double step) {
    const VectorXd spread = Eigen::Map<const VectorXd>(spread_.data(), count_);
    return {Problem(std::move(blocks_), std::move(blocks), std::move(costs)), spread, step};
  }

  std::vector<VariableBlock> blocks_;
  std::vector<double> spread_;
  int count_ = 0;
};

/// A foot at (x, y) within `spread` of it.
struct Foot {
  double x, y, spread;
};

/// Footholds on the terrain at the given feet, in one variable block; the
/// indices of their S^x.
std::vector<int> addFootholds(Variables& variables, const Terrain& terrain, const std::vector<Foot>& feet) {
  VectorXd initial(3 * static_cast<int>(feet.size())), spread(initial.size());
  for (std::size_t k = 0; k < feet.size(); ++k) {
    const Foot& f = feet[k];
    initial.segment<3>(3 * static_cast<int>(k)) << f.x, f.y, terrain.height(f.x, f.y);
    spread.segment<3>(3 * static_cast<int>(k)) << f.spread, f.spread, kFootSpread;
  }
  const int offset = variables.add("footholds", initial, spread);
  std::vector<int> indices;
  for (std::size_t k = 0; k < feet.size(); ++k) indices.push_back(offset + 3 * static_cast<int>(k));
  return indices;
}

/// Leg λ of K: pairs front to back, left before right, as docs/scenario.md lists them.
Vector3d nominalFoot(int leg, int leg_count) {
  if (leg_count == 1) return {0.0, 0.0, -0.45};
  const int pairs = (leg_count + 1) / 2;
  const double x = pairs == 1 ? 0.0 : 0.35 * (1.0 - 2.0 * (leg / 2) / (pairs - 1.0));
  return {x, leg % 2 == 0 ? 0.2 : -0.2, -0.45};
}

std::vector<int> kTrotPairLegs() { return {0, 3}; }

/// What a phase block sees: K legs, four intervals in two phases, all legs
/// down on [0, 2), then the legs of `span` on [2, 4). A block over `span`
/// starts at interval 2, and a leg down in both phases keeps one foothold.
struct Horizon {
  Variables variables;
  Layout layout;
  KnotReference reference;
  PhaseSpan span;
  std::vector<Leg> robot_legs;
};

/// The horizon of `spans`, laid end to end from interval 0; the block under
/// test is over spans[1].
Horizon horizonOf(int leg_count, std::vector<PhaseSpan> spans, const Terrain& terrain, double foot_spread,
                  double yaw) {
  const int kIntervals = spans.back().end_interval;
  Horizon h;
  Layout& layout = h.layout;
  layout.dt = kDt;
  layout.leg_count = leg_count;
  layout.interval_count = kIntervals;
  layout.knot_count = kIntervals + 1;
  layout.spans = std::move(spans);
  h.span = layout.spans[1];
  layout.schedule = std::make_shared<ContactSchedule>(layout.spans, leg_count, kIntervals);
  layout.force.assign(static_cast<std::size_t>(kIntervals * leg_count), -1);

  const int knots = layout.knot_count;
  VectorXd com(3 * knots), lin(3 * knots), ang(3 * knots);
  for (int i = 0; i < knots; ++i) {
    const Vector3d c(0.05 * i, 0.01 * i, 0.45), l(kMass * 0.5, kMass * 0.1, 0.0), k(0.2, -0.1, 0.05 * i);
    com.segment<3>(3 * i) = c;
    lin.segment<3>(3 * i) = l;
    ang.segment<3>(3 * i) = k;
    h.reference.com.push_back(c);
    h.reference.lin_mom.push_back(l + Vector3d(1.0, -2.0, 0.5));
    h.reference.ang_mom.push_back(Vector3d(0.1, 0.0, -0.2));
    h.reference.yaw.push_back(yaw);
  }
  layout.com = h.variables.add("com", com, 0.05);
  layout.lin_mom = h.variables.add("lin_mom", lin, 2.0);
  layout.ang_mom = h.variables.add("ang_mom", ang, 0.5);

  for (const PhaseSpan& span : layout.spans) {
    const int n = span.intervalCount();
    VectorXd initial = VectorXd::Zero(3 * n);
    for (int j = 0; j < n && !span.legs.empty(); ++j)
      initial[3 * j + 2] = kMass * kGravity / static_cast<double>(span.legs.size());
    for (int leg : span.legs) {
      const int offset = h.variables.add("force", initial, 20.0);
      for (int j = 0; j < n; ++j)
        layout.force[static_cast<std::size_t>((span.first_interval + j) * leg_count + leg)] = offset + 3 * j;
    }
  }
  for (const ContactRun& run : layout.schedule->runs()) {
    const Vector3d foot = nominalFoot(run.leg, leg_count);
    layout.foothold.push_back(addFootholds(h.variables, terrain, {{foot.x(), foot.y(), foot_spread}}).front());
    h.reference.footholds.push_back(
        Vector3d(foot.x() + 0.02, foot.y() - 0.01, terrain.height(foot.x(), foot.y()) + 0.01));
  }
  for (int i = 0; i < kIntervals; ++i) h.reference.external_force.push_back(Vector3d(5.0, -3.0, 1.0) * (i % 2));
  for (int leg = 0; leg < leg_count; ++leg)
    h.robot_legs.push_back({"leg " + std::to_string(leg), nominalFoot(leg, leg_count), Vector3d(0.15, 0.1, 0.1)});
  return h;
}

Horizon horizon(int leg_count, std::vector<int> legs, const Terrain& terrain, double foot_spread = kFootSpread,
                double yaw = 0.0) {
  std::vector<int> all(static_cast<std::size_t>(leg_count));
  std::iota(all.begin(), all.end(), 0);
  return horizonOf(leg_count, {PhaseSpan{0, 0, 2, all}, PhaseSpan{1, 2, 4, std::move(legs)}}, terrain, foot_spread,
                   yaw);
}

/// A quadruped whose air runs have every kind of end: leg 3 up from the start
/// to interval 1 (a free first end), legs 1 and 2 up on 2..4 between two
/// footholds and again on 6..7 to the end (a free last end).
Horizon swingHorizon(const Terrain& terrain, double yaw = 0.0) {
  Horizon h = horizonOf(4,
                        {PhaseSpan{0, 0, 2, {0, 1, 2}}, PhaseSpan{1, 2, 5, kTrotPairLegs()},
                         PhaseSpan{2, 5, 6, {0, 1, 2, 3}}, PhaseSpan{3, 6, 8, kTrotPairLegs()}},
                        terrain, kFootSpread, yaw);
  return h;
}

/// The positions P_λ,j of optimized swings: kSwingLift above the nominal
/// foot, moving forward, each within `spread` of it horizontally.
constexpr double kSwingLift = 0.08;  ///< [m]

void addSwings(Horizon& h, const Terrain& terrain, double spread = kFootSpread) {
  Layout& layout = h.layout;
  layout.air_runs = airRuns(*layout.schedule);
  layout.swing.assign(static_cast<std::size_t>(layout.knot_count * layout.leg_count), -1);
  for (const AirRun& run : layout.air_runs) {
    if (!run.hasVariables()) continue;
    const int first = run.firstVariableKnot(), last = run.lastVariableKnot();
    VectorXd initial(3 * (last + 1 - first)), spreads(initial.size());
    for (int j = first; j <= last; ++j) {
      const Vector3d foot = nominalFoot(run.leg, layout.leg_count) + Vector3d(0.03 * j, 0.0, 0.45);
      initial.segment<3>(3 * (j - first)) << foot.x(), foot.y(), terrain.height(foot.x(), foot.y()) + kSwingLift;
      spreads.segment<3>(3 * (j - first)) << spread, spread, kFootSpread;
    }
    const int offset = h.variables.add("swing", initial, spreads);
    for (int j = first; j <= last; ++j)
      layout.swing[static_cast<std::size_t>(j * layout.leg_count + run.leg)] = offset + 3 * (j - first);
  }
}

/// The base orientation θ_i = tilt + (0, 0, 0.05 i) at every knot, within
/// kOrientationSpread of it: the rigid-body model's variables.
constexpr double kOrientationSpread = 0.25;  ///< [rad]

void addOrientation(Horizon& h, const Vector3d& tilt) {
  VectorXd theta(3 * h.layout.knot_count);
  for (int i = 0; i < h.layout.knot_count; ++i) theta.segment<3>(3 * i) = tilt + Vector3d(0.0, 0.0, 0.05 * i);
  h.layout.orientation = h.variables.add("orientation", theta, kOrientationSpread);
}

/// The phase durations as variables (gait.optimize_durations): d_p near
/// n_p Δt, within kDurationSpread of it, so that h_p = d_p / n_p varies.
constexpr double kDurationSpread = 0.05;  ///< [s]

void addDurations(Horizon& h) {
  VectorXd durations(static_cast<int>(h.layout.spans.size()));
  for (std::size_t p = 0; p < h.layout.spans.size(); ++p)
    durations[static_cast<int>(p)] = h.layout.spans[p].intervalCount() * kDt * (1.0 + 0.1 * static_cast<double>(p));
  h.layout.duration = h.variables.add("durations", durations, kDurationSpread);
}

/// Roll and pitch away from level, and a yaw.
const Vector3d kTilted(0.2, -0.3, 0.4);

/// A principal inertia, and a full one with products of inertia [kg m²].
Eigen::Matrix3d diagonalInertia() { return Vector3d(0.4, 1.1, 1.3).asDiagonal(); }
Eigen::Matrix3d fullInertia() {
  Eigen::Matrix3d I;
  I << 0.4, 0.05, -0.08, 0.05, 1.1, 0.03, -0.08, 0.03, 1.3;
  return I;
}

const std::vector<int> kQuadrupedLegs{0, 1, 2, 3};
const std::vector<int> kTrotPair{0, 3};

enum class Timing { fixed, optimized };

BlockUnderTest dynamics(int leg_count, std::vector<int> legs, bool angular = true, Timing timing = Timing::fixed) {
  const FlatTerrain ground;
  Horizon h = horizon(leg_count, std::move(legs), ground);
  if (!angular) h.layout.ang_mom = -1;  // point_mass: rows (5) and (6) alone
  if (timing == Timing::optimized) addDurations(h);
  return std::move(h.variables)
      .with(std::make_unique<CentroidalDynamicsConstraint>(h.layout, h.reference, kMass, Vector3d(0, 0, -kGravity),
                                                           h.span.first_interval, h.span.end_interval, h.span.legs));
}

BlockUnderTest friction(std::shared_ptr<const Terrain> terrain, std::optional<double> max_normal_force,
                        std::vector<int> legs = kQuadrupedLegs, double foot_spread = kFootSpread,
                        double step = kStep) {
  Horizon h = horizon(4, std::move(legs), *terrain, foot_spread);
  return std::move(h.variables)
      .with(std::make_unique<FrictionPyramidConstraint>(h.layout, kMu, max_normal_force, terrain,
                                                        h.span.first_interval, h.span.end_interval, h.span.legs),
            step);
}

BlockUnderTest reachability(double yaw) {
  const FlatTerrain ground;
  Horizon h = horizon(4, kTrotPair, ground, kFootSpread, yaw);
  return std::move(h.variables)
      .with(std::make_unique<ReachabilityConstraint>(h.layout, h.reference, h.robot_legs, h.span.first_interval,
                                                     h.span.end_interval, h.span.legs));
}

BlockUnderTest orientationDynamics(const Eigen::Matrix3d& inertia, const Vector3d& tilt,
                                   Timing timing = Timing::fixed) {
  const FlatTerrain ground;
  Horizon h = horizon(4, kTrotPair, ground);
  addOrientation(h, tilt);
  if (timing == Timing::optimized) addDurations(h);
  return std::move(h.variables)
      .with(std::make_unique<OrientationDynamicsConstraint>(h.layout, inertia, 0, h.layout.interval_count));
}

BlockUnderTest bodyReachability(std::vector<int> legs, const Vector3d& tilt) {
  const FlatTerrain ground;
  Horizon h = horizon(4, std::move(legs), ground);
  addOrientation(h, tilt);
  return std::move(h.variables)
      .with(std::make_unique<BodyReachabilityConstraint>(h.layout, h.robot_legs, h.span.first_interval,
                                                         h.span.end_interval, h.span.legs));
}

/// The tilted body's box of a trot pair with the L1 slacks of a foot held
/// from the start (core/problem/elastic_start.h): s⁺ and s⁻ on the rows of
/// the pair's first leg.
BlockUnderTest elasticBodyReachability() {
  const FlatTerrain ground;
  Horizon h = horizon(4, kTrotPair, ground);
  addOrientation(h, kTilted);
  auto block = std::make_unique<BodyReachabilityConstraint>(h.layout, h.robot_legs, h.span.first_interval,
                                                            h.span.end_interval, h.span.legs);
  const int rows = block->rows();
  const int first = h.variables.add("start slack", VectorXd::Constant(2 * rows, 0.01), 0.005);
  std::vector<int> plus(static_cast<std::size_t>(rows), -1), minus(static_cast<std::size_t>(rows), -1);
  for (int r = 0; r < rows; ++r) {
    if (block->describeRow(r).leg != kTrotPair.front()) continue;
    plus[static_cast<std::size_t>(r)] = first + 2 * r;
    minus[static_cast<std::size_t>(r)] = first + 2 * r + 1;
  }
  return std::move(h.variables).with(std::make_unique<ElasticConstraint>(std::move(block), plus, minus));
}

/// The swing feet's box at their knots, turned with the reference heading
/// or, with `tilt`, with the base orientation.
BlockUnderTest swingReachability(std::optional<Vector3d> tilt) {
  const FlatTerrain ground;
  Horizon h = swingHorizon(ground, 0.3);
  addSwings(h, ground);
  if (!tilt) {
    return std::move(h.variables)
        .with(std::make_unique<ReachabilityConstraint>(h.layout, h.reference, h.robot_legs, airFeet(h.layout)));
  }
  addOrientation(h, *tilt);
  return std::move(h.variables)
      .with(std::make_unique<BodyReachabilityConstraint>(h.layout, h.robot_legs, airFeet(h.layout)));
}

BlockUnderTest swingClearance(std::shared_ptr<const Terrain> terrain, double spread = kFootSpread,
                              double step = kStep) {
  Horizon h = swingHorizon(*terrain);
  addSwings(h, *terrain, spread);
  const std::vector<std::shared_ptr<const HeightField>> fields(h.layout.air_runs.size(), heightFieldOf(terrain));
  return std::move(h.variables).with(std::make_unique<SwingClearanceConstraint>(h.layout, 0.03, fields), step);
}

BlockUnderTest swingSmoothness() {
  const FlatTerrain ground;
  Horizon h = swingHorizon(ground);
  addSwings(h, ground);
  QuadraticCost cost = swingSmoothnessCost(h.layout, 1e-3);
  return std::move(h.variables).with(std::move(cost));
}

BlockUnderTest apexHeight() {
  const FlatTerrain ground;
  Horizon h = horizon(4, {}, ground);
  return std::move(h.variables).with(std::make_unique<plugins::ApexHeightConstraint>("apex", h.layout, 2, 3, 0.1));
}

/// The objective's cost blocks on a trot pair.
BlockUnderTest cost(const std::function<QuadraticCost(const Horizon&)>& make, bool orientation = false) {
  const FlatTerrain ground;
  Horizon h = horizon(4, kTrotPair, ground, kFootSpread, orientation ? 0.3 : 0.0);
  if (orientation) addOrientation(h, kTilted);
  QuadraticCost built = make(h);
  return std::move(h.variables).with(std::move(built));
}

BlockUnderTest terrainContact(std::shared_ptr<const Terrain> terrain, const std::vector<Foot>& feet,
                              double step = kStep) {
  Variables variables;
  std::vector<int> footholds = addFootholds(variables, *terrain, feet);
  return std::move(variables).with(std::make_unique<TerrainContactConstraint>(std::move(footholds), terrain), step);
}

/// Feet on both sides of an edge at x and one inside its band.
std::vector<Foot> aroundEdge(double x) {
  return {{x - 0.1, 0.1, kFootSpread}, {x, -0.2, kEdgeSpread}, {x + 0.1, 0.3, kFootSpread}};
}

std::shared_ptr<const Terrain> heightmap() {
  HeightGrid grid;
  grid.rows = 4;
  grid.cols = 5;
  grid.resolution = 0.2;
  grid.origin = {-0.4, -0.3};
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) grid.heights.push_back(0.04 * std::sin(1.1 * c + 0.6 * r) + 0.01 * r * c);
  return std::make_shared<HeightmapTerrain>(grid);
}

BlockUnderTest durationSum() {
  Variables variables;
  variables.add("durations", (VectorXd(3) << 0.2, 0.3, 0.5).finished(), 0.05);
  return std::move(variables).with(std::make_unique<DurationSumConstraint>(0, 3, 1.0));
}

BlockUnderTest fixedValue() {
  Variables variables;
  variables.add("x", (VectorXd(5) << 0.3, -1.0, 2.0, 0.0, 4.0).finished(), 0.5);
  return std::move(variables).with(
      std::make_unique<FixedValueConstraint>("fixed", std::vector<int>{0, 2, 3}, std::vector<double>{0.0, 1.0, -2.0}));
}

BlockUnderTest footholdRegion() {
  const FlatTerrain ground;
  Variables variables;
  std::vector<int> footholds = addFootholds(variables, ground, {{0.3, 0.2, kFootSpread}, {-0.3, -0.2, kFootSpread}});
  const std::vector<GroundBox> boxes{{Vector2d(0.25, 0.1), Vector2d(0.4, 0.3)},
                                     {Vector2d(-0.35, -0.3), Vector2d(-0.2, -0.15)}};
  return std::move(variables).with(std::make_unique<FootholdRegionConstraint>(std::move(footholds), boxes));
}

/// A square stone, a triangle and a disc, at three heights.
std::vector<Stone> testStones() {
  Stone square, triangle, disc;
  square.vertices = {{0.0, 0.0}, {0.3, 0.0}, {0.3, 0.3}, {0.0, 0.3}};
  square.height = 0.1;
  triangle.vertices = {{0.5, -0.2}, {0.9, -0.1}, {0.6, 0.2}};
  triangle.height = 0.04;
  disc.shape = Stone::Shape::circle;
  disc.center = {1.2, 0.1};
  disc.radius = 0.15;
  disc.height = 0.0;
  return {square, triangle, disc};
}

std::shared_ptr<const Terrain> stones() { return std::make_shared<StonesTerrain>(testStones(), 1.0); }

BlockUnderTest stoneRegion() {
  const std::vector<Stone> list = testStones();
  Variables variables;
  std::vector<int> footholds = addFootholds(
      variables, *stones(), {{0.15, 0.2, kFootSpread}, {0.65, -0.02, kFootSpread}, {1.25, 0.05, kFootSpread}});
  return std::move(variables).with(std::make_unique<StoneRegionConstraint>(footholds, list, 0.02));
}

BlockUnderTest comCorridor() {
  Variables variables;
  VectorXd knots(9);
  knots << 0.0, 0.0, 0.45, 0.1, 0.05, 0.45, 0.2, 0.1, 0.46;
  const int com = variables.add("com", knots, 0.1);
  return std::move(variables).with(std::make_unique<ComCorridorConstraint>(
      std::vector<int>{com, com + 3, com + 6},
      std::vector<Vector2d>{Vector2d(0.0, 0.02), Vector2d(0.12, 0.0), Vector2d(0.18, 0.1)},
      std::vector<double>{0.1, 0.2, 0.15}));
}

std::shared_ptr<const Terrain> flat() { return std::make_shared<FlatTerrain>(0.1); }
/// An incline under every foot, away from its edge at x = −1.
std::shared_ptr<const Terrain> incline() { return std::make_shared<SlopeTerrain>(-1.0, 0.3); }
/// The edge of an incline under the front feet (x = 0.35).
std::shared_ptr<const Terrain> inclineEdge() { return std::make_shared<SlopeTerrain>(0.35, 0.3); }
std::shared_ptr<const Terrain> rough() { return std::make_shared<RoughTerrain>(0.03, 0.4, 3u); }

/// The friction block on rough ground (nonlinear in S) with slack: s⁺ on
/// every row, s⁻ on every other one.
BlockUnderTest elasticFriction() {
  const std::shared_ptr<const Terrain> terrain = rough();
  Horizon h = horizon(4, kQuadrupedLegs, *terrain, kFootSpread);
  auto block = std::make_unique<FrictionPyramidConstraint>(h.layout, kMu, kMaxNormalForce, terrain,
                                                           h.span.first_interval, h.span.end_interval, h.span.legs);
  const int rows = block->rows();
  const int first = h.variables.add("slack", VectorXd::Constant(2 * rows, 0.5), 0.4);
  std::vector<int> plus(static_cast<std::size_t>(rows)), minus(static_cast<std::size_t>(rows), -1);
  for (int r = 0; r < rows; ++r) {
    plus[static_cast<std::size_t>(r)] = first + r;
    if (r % 2 == 1) minus[static_cast<std::size_t>(r)] = first + rows + r;
  }
  return std::move(h.variables).with(std::make_unique<ElasticConstraint>(std::move(block), plus, minus));
}

BlockUnderTest upperBoundRows() {
  Variables variables;
  variables.add("x", (VectorXd(4) << 1.0, -2.0, 0.5, 3.0).finished(), 0.5);
  return std::move(variables).with(std::make_unique<UpperBoundRows>("bounds", std::vector<int>{3, 1},
                                                                    std::vector<double>{2.0, 0.0}, "x ≤ u", "N"));
}

}  // namespace

const std::vector<BlockVariant>& blockVariants() {
  static const std::vector<BlockVariant> variants{
      {"dynamics_flight", [] { return dynamics(4, {}); }},
      {"dynamics_hopper", [] { return dynamics(1, {0}); }},
      {"dynamics_trot_pair", [] { return dynamics(4, kTrotPair); }},
      {"dynamics_hexapod_stance", [] { return dynamics(6, {0, 1, 2, 3, 4, 5}); }},
      {"dynamics_point_mass_trot_pair", [] { return dynamics(4, kTrotPair, false); }},
      {"dynamics_timed_flight", [] { return dynamics(4, {}, true, Timing::optimized); }},
      {"dynamics_timed_trot_pair", [] { return dynamics(4, kTrotPair, true, Timing::optimized); }},
      {"dynamics_timed_hexapod_stance", [] { return dynamics(6, {0, 1, 2, 3, 4, 5}, true, Timing::optimized); }},
      {"dynamics_timed_point_mass_trot_pair", [] { return dynamics(4, kTrotPair, false, Timing::optimized); }},
      {"dynamics_timed_point_mass_flight", [] { return dynamics(4, {}, false, Timing::optimized); }},
      {"friction_flat", [] { return friction(flat(), std::nullopt); }},
      {"friction_flat_max_force", [] { return friction(flat(), kMaxNormalForce, kTrotPair); }},
      {"friction_slope", [] { return friction(incline(), std::nullopt); }},
      {"friction_slope_max_force", [] { return friction(incline(), kMaxNormalForce, kTrotPair); }},
      {"friction_slope_edge_max_force",
       [] { return friction(inclineEdge(), kMaxNormalForce, kQuadrupedLegs, kEdgeSpread, kEdgeStep); }},
      {"friction_rough_max_force", [] { return friction(rough(), kMaxNormalForce); }},
      {"terrain_contact_flat", [] { return terrainContact(flat(), aroundEdge(0.0)); }},
      {"terrain_contact_slope", [] { return terrainContact(incline(), aroundEdge(0.0)); }},
      {"terrain_contact_slope_edge",
       [] { return terrainContact(std::make_shared<SlopeTerrain>(0.2, -0.4), aroundEdge(0.2), kEdgeStep); }},
      {"terrain_contact_step",
       [] { return terrainContact(std::make_shared<StepTerrain>(0.3, 0.1), aroundEdge(0.3), kEdgeStep); }},
      {"terrain_contact_stairs",
       [] {
         return terrainContact(std::make_shared<StairsTerrain>(0.2, 0.12, 0.25, 3),
                               {{0.2, 0.0, kEdgeSpread}, {0.45, 0.1, kEdgeSpread}, {0.7, -0.1, kEdgeSpread},
                                {0.58, 0.2, kFootSpread}, {1.2, 0.0, kFootSpread}},
                               kEdgeStep);
       }},
      {"terrain_contact_gap",
       [] { return terrainContact(std::make_shared<GapTerrain>(0.3, 0.2), aroundEdge(0.3)); }},
      {"terrain_contact_rough", [] { return terrainContact(rough(), aroundEdge(0.0)); }},
      {"terrain_contact_stones",
       [] {
         // On a top, in the bands of a side, a corner and a rim, and between stones.
         return terrainContact(stones(), {{0.15, 0.15, kFootSpread}, {0.3, 0.15, kEdgeSpread},
                                          {0.3, 0.3, kEdgeSpread}, {1.35, 0.1, kEdgeSpread},
                                          {0.75, 0.05, kEdgeSpread}, {0.4, 0.4, kFootSpread}},
                               kEdgeStep);
       }},
      {"terrain_contact_heightmap",
       [] {
         // Inside the grid and beyond its border, where the height is clamped.
         return terrainContact(heightmap(), {{0.0, 0.0, kFootSpread}, {0.25, 0.15, kFootSpread},
                                             {-0.3, 0.2, kFootSpread}, {1.0, 0.0, kFootSpread}});
       }},
      {"reachability", [] { return reachability(0.0); }},
      {"reachability_turned", [] { return reachability(0.3); }},
      {"orientation_dynamics", [] { return orientationDynamics(diagonalInertia(), kTilted); }},
      {"orientation_dynamics_level", [] { return orientationDynamics(diagonalInertia(), Vector3d::Zero()); }},
      {"orientation_dynamics_full_inertia", [] { return orientationDynamics(fullInertia(), kTilted); }},
      {"orientation_dynamics_timed",
       [] { return orientationDynamics(fullInertia(), kTilted, Timing::optimized); }},
      {"body_reachability", [] { return bodyReachability(kTrotPair, kTilted); }},
      {"body_reachability_level", [] { return bodyReachability(kQuadrupedLegs, Vector3d::Zero()); }},
      {"fixed_value", fixedValue},
      {"elastic_friction_rough", elasticFriction},
      {"elastic_body_reachability", elasticBodyReachability},
      {"upper_bound_rows", upperBoundRows},
      {"duration_sum", durationSum},
      {"foothold_region", footholdRegion},
      {"stone_region", stoneRegion},
      {"com_corridor", comCorridor},
      {"plugin_apex_height", apexHeight},
      {"swing_reachability", [] { return swingReachability(std::nullopt); }},
      {"swing_reachability_body", [] { return swingReachability(kTilted); }},
      {"swing_reachability_body_level", [] { return swingReachability(Vector3d::Zero()); }},
      {"swing_clearance_flat", [] { return swingClearance(flat()); }},
      {"swing_clearance_slope", [] { return swingClearance(incline()); }},
      {"swing_clearance_rough", [] { return swingClearance(rough()); }},
      {"swing_clearance_stairs_edges",
       [] {
         // Stairs whose edges fall under the swing feet (steps of 3 cm at the 3 cm strides).
         return swingClearance(std::make_shared<StairsTerrain>(-0.4, 0.02, 0.03, 40), kEdgeSpread, kEdgeStep);
       }},
      {"cost_linear_momentum",
       [] { return cost([](const Horizon& h) { return linearMomentumCost(h.layout, h.reference); }); }},
      {"cost_angular_momentum",
       [] { return cost([](const Horizon& h) { return angularMomentumCost(h.layout, h.reference, 1.5); }); }},
      {"cost_force", [] { return cost([](const Horizon& h) { return forceCost(h.layout, h.span, 1e-4); }); }},
      {"cost_foothold",
       [] { return cost([](const Horizon& h) { return footholdCost(h.layout, h.reference, h.span, 10.0); }); }},
      {"cost_swing_smoothness", swingSmoothness},
      {"cost_orientation",
       [] { return cost([](const Horizon& h) { return orientationCost(h.layout, h.reference, 10.0); }, true); }},
  };
  return variants;
}

}  // namespace kleg::test
