#include "kleg/core/scenario/scenario.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "kleg/core/input/limits.h"
#include "kleg/core/input/utf8.h"
#include "kleg/core/model/phase.h"
#include "kleg/core/scenario/leg_name.h"
#include "kleg/core/scenario/urdf_robot_loader.h"
#include "kleg/core/terrain/smooth_edge.h"
#include "kleg/core/terrain/stones_terrain.h"
#include "kleg/core/terrain/terrain_registry.h"

namespace kleg {
namespace {

std::string fileStem(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

/// A place in the plane [m].
Eigen::Vector2d place(const ConfigNode& node) { return node.asVector(2, limits::kCoordinate, "m"); }
/// A leg's offset or reach [m].
Eigen::Vector3d legVector(const ConfigNode& node) { return node.asVector(3, limits::kRobotSize, "m"); }

/// One push is [fx, fy, fz] or {force, start, duration}; several are a list of those.
std::vector<ConfigNode> pushNodes(const ConfigNode& external_force) {
  const bool many = external_force.isSequence() && external_force.size() > 0 &&
                    !external_force[std::size_t{0}].isScalar();
  if (!many) return {external_force};
  std::vector<ConfigNode> nodes;
  for (std::size_t i = 0; i < external_force.size(); ++i) nodes.push_back(external_force[i]);
  return nodes;
}

/// [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], symmetric positive definite [kg m²].
Eigen::Matrix3d loadInertia(const ConfigNode& node) {
  const std::size_t n = node.isSequence() ? node.size() : 0;
  if (n != 3 && n != 6)
    node.fail("must be [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m²)");
  const Eigen::VectorXd v = node.asVector(static_cast<int>(n), limits::kInertia, "kg m²");
  Eigen::Matrix3d inertia = v.head<3>().asDiagonal();
  if (n == 6) {
    inertia(0, 1) = inertia(1, 0) = v[3];
    inertia(0, 2) = inertia(2, 0) = v[4];
    inertia(1, 2) = inertia(2, 1) = v[5];
  }
  const Eigen::Vector3d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  if (!(eigen.minCoeff() > 1e-12 * eigen.cwiseAbs().maxCoeff()) || !(eigen.minCoeff() > 0.0))
    node.fail("must be positive definite (its smallest eigenvalue is " + std::to_string(eigen.minCoeff()) +
              " kg m²)");
  return inertia;
}

/// robot.swing_height, at most the nominal height.
void loadSwingHeight(const ConfigNode& node, Robot& robot) {
  if (!node.has("swing_height")) return;
  const ConfigNode swing = node["swing_height"];
  robot.swing_height = swing.nonNegative();
  if (robot.swing_height > robot.nominal_height)
    swing.fail("must be at most robot.nominal_height (" + std::to_string(robot.nominal_height) +
               " m): a swing foot does not rise above the CoM");
}

/// robot.swing and robot.swing_clearance; the clearance at most the height
/// of every leg's reach box, which a swing foot cannot rise above.
void loadSwing(const ConfigNode& node, Robot& robot) {
  if (node.has("swing")) {
    const std::string mode = node["swing"].asText();
    if (mode == "optimized")
      robot.swing = SwingMode::optimized;
    else if (mode != "drawn")
      node["swing"].fail("must be 'drawn' or 'optimized', not '" + mode + "'");
  }
  if (!node.has("swing_clearance")) return;
  const ConfigNode clearance = node["swing_clearance"];
  robot.swing_clearance = clearance.nonNegative(limits::kRobotSize, "m");
  for (const Leg& leg : robot.legs)
    if (robot.swing_clearance > 2.0 * leg.range.z())
      clearance.fail("must be at most the height of leg " + leg.name + "'s reach box (" +
                     std::to_string(2.0 * leg.range.z()) + " m): its foot cannot rise higher");
}

Robot loadRobot(const ConfigNode& node) {
  node.allowOnly({"mass", "nominal_height", "max_normal_force", "swing_height", "swing", "swing_clearance", "inertia",
                  "legs"});
  Robot robot;
  robot.mass = node["mass"].positive(limits::kMass, "kg");
  robot.nominal_height = node["nominal_height"].positive(limits::kRobotSize, "m");
  if (node.has("max_normal_force")) robot.max_normal_force = node["max_normal_force"].positive();
  loadSwingHeight(node, robot);
  if (node.has("inertia")) robot.inertia = loadInertia(node["inertia"]);
  robot.legs = loadLegList(node["legs"], [](const ConfigNode& leg, std::size_t i) {
    leg.allowOnly({"name", "nominal", "range"});
    Leg l;
    l.name = legName(leg, i);
    l.nominal = legVector(leg["nominal"]);
    l.range = legVector(leg["range"]);
    if ((l.range.array() < 0.0).any()) leg["range"].fail("ranges must not be negative");
    return l;
  });
  loadSwing(node, robot);
  return robot;
}

ExternalPush loadPush(const ConfigNode& node) {
  ExternalPush push;
  if (node.isSequence()) {
    push.force = node.asVector(3, limits::kForce, "N");
    return push;
  }
  node.allowOnly({"force", "start", "duration"});
  push.force = node["force"].asVector(3, limits::kForce, "N");
  push.start = node.number("start", 0.0);
  if (node.has("duration")) push.duration = node["duration"].positive();
  return push;
}

Environment loadEnvironment(const ConfigNode& root) {
  Environment env;
  if (!root.has("environment")) {
    env.terrain = makeFlatTerrain(0.0);
    return env;
  }
  const ConfigNode node = root["environment"];
  node.allowOnly({"gravity", "friction", "terrain", "external_force", "no_go"});
  if (node.has("gravity")) env.gravity = node["gravity"].positive(limits::kGravity, "m/s²");
  if (node.has("friction")) env.friction = node["friction"].positive(limits::kFriction, "");
  env.terrain = node.has("terrain") ? std::shared_ptr<const Terrain>(makeTerrain(node["terrain"]))
                                    : makeFlatTerrain(0.0);
  if (node.has("external_force")) {
    const std::vector<ConfigNode> pushes = pushNodes(node["external_force"]);
    if (pushes.size() > static_cast<std::size_t>(limits::kPushes))
      node["external_force"].fail("has " + std::to_string(pushes.size()) + " pushes; at most " +
                                  std::to_string(limits::kPushes) + " are accepted");
    for (const ConfigNode& push : pushes) env.external_forces.push_back(loadPush(push));
  }
  env.no_go = loadNoGoRegions(node);
  return env;
}

StartState loadStartState(const ConfigNode& node) {
  node.allowOnly({"com", "lin_mom", "ang_mom", "orientation"});
  StartState state;
  if (node.has("com")) state.com = node["com"].asVector(3, limits::kCoordinate, "m");
  if (node.has("lin_mom")) state.lin_mom = node["lin_mom"].asVector(3, limits::kMomentum, "kg m/s");
  if (node.has("ang_mom")) state.ang_mom = node["ang_mom"].asVector(3, limits::kMomentum, "kg m²/s");
  if (node.has("orientation")) state.orientation = node["orientation"].asVector(3, limits::kAngle, "rad");
  return state;
}

/// {LEG: [x, y, z]}, by leg name.
std::map<int, Eigen::Vector3d> loadStanceFeet(const ConfigNode& node, const Robot& robot) {
  if (!node.isMap()) node.fail("must map leg names to footholds, as {LF: [x, y, z]}");
  std::map<int, Eigen::Vector3d> feet;
  for (const std::string& name : node.keys()) {
    const auto leg = std::find_if(robot.legs.begin(), robot.legs.end(), [&](const Leg& l) { return l.name == name; });
    if (leg == robot.legs.end()) {
      std::string legs;
      for (const Leg& l : robot.legs) legs += (legs.empty() ? "" : ", ") + l.name;
      node[name].fail("the robot has no leg " + name + " (its legs: " + legs + ")");
    }
    const int index = static_cast<int>(leg - robot.legs.begin());
    if (feet.count(index)) node[name].fail("given twice");
    feet[index] = node[name].asVector(3, limits::kCoordinate, "m");
  }
  return feet;
}

std::vector<ExternalPush> loadPushes(const ConfigNode& node) {
  const std::vector<ConfigNode> pushes = pushNodes(node);
  if (pushes.size() > static_cast<std::size_t>(limits::kPushes))
    node.fail("has " + std::to_string(pushes.size()) + " pushes; at most " + std::to_string(limits::kPushes) +
              " are accepted");
  std::vector<ExternalPush> loaded;
  for (const ConfigNode& push : pushes) loaded.push_back(loadPush(push));
  return loaded;
}

Simulation loadSimulation(const ConfigNode& root) {
  Simulation simulation;
  if (!root.has("simulation")) return simulation;
  const ConfigNode node = root["simulation"];
  node.allowOnly({"pushes"});
  if (node.has("pushes")) simulation.pushes = loadPushes(node["pushes"]);
  return simulation;
}

/// A heading [rad] within a whole turn either way (so that a turn of up to
/// 4π stays possible): beyond it, it was almost surely written in degrees.
double heading(const ConfigNode& node, const std::string& key, double fallback) {
  const double yaw = node.number(key, fallback);
  constexpr double kTurn = 2.0 * 3.14159265358979323846;
  if (std::abs(yaw) > kTurn) {
    char meant[96];
    std::snprintf(meant, sizeof meant, "headings are in radians: did you mean %.4g (%g°)?", yaw * kTurn / 360.0, yaw);
    node[key].fail(quantityText(yaw, "rad") + " is more than a whole turn; " + meant);
  }
  return yaw;
}

Task loadTask(const ConfigNode& root, const Robot& robot) {
  Task task;
  const ConfigNode node = root["task"];
  node.allowOnly({"start", "goal", "yaw", "start_yaw", "final", "start_state", "start_time", "stance_feet"});
  if (node.has("start_state")) task.start_state = loadStartState(node["start_state"]);
  if (node.has("start_time")) task.start_time = node["start_time"].nonNegative();
  if (node.has("stance_feet")) task.stance_feet = loadStanceFeet(node["stance_feet"], robot);
  task.start = place(node["start"]);
  task.goal = place(node["goal"]);
  task.yaw = heading(node, "yaw", 0.0);
  task.start_yaw = heading(node, "start_yaw", task.yaw);
  if (node.has("final")) {
    const ConfigNode final_node = node["final"];
    final_node.allowOnly({"com_xy", "rest"});
    task.final_com_xy = final_node.boolean("com_xy", true);
    task.final_rest = final_node.boolean("rest", true);
  }
  return task;
}

Weights loadWeights(const ConfigNode& root) {
  Weights w;
  if (!root.has("weights")) return w;
  const ConfigNode node = root["weights"];
  node.allowOnly({"k", "F", "S", "theta", "swing"});
  if (node.has("k")) w.k = node["k"].nonNegative();
  if (node.has("theta")) w.theta = node["theta"].nonNegative();
  if (node.has("F")) w.F = node["F"].nonNegative();
  if (node.has("S")) w.S = node["S"].nonNegative();
  if (node.has("swing")) w.swing = node["swing"].nonNegative();
  return w;
}

/// The terrain pass's limits, by key: each positive and finite.
constexpr std::pair<const char*, double PlannerSettings::*> kPlannerLimits[] = {
    {"max_body_slope", &PlannerSettings::max_body_slope},
    {"max_foothold_slope", &PlannerSettings::max_foothold_slope},
    {"step_reach_share", &PlannerSettings::step_reach_share},
    {"body_clearance", &PlannerSettings::body_clearance},
    {"foot_clearance", &PlannerSettings::foot_clearance},
    {"area_margin", &PlannerSettings::area_margin},
    {"max_detour", &PlannerSettings::max_detour},
    {"max_ground_cells", &PlannerSettings::max_ground_cells},
};

/// Reports the first field `validate()` refuses at its key, as "key: why".
void failIfInvalid(const ConfigNode& node, const std::string& why) {
  if (why.empty()) return;
  const std::string key = why.substr(0, why.find(':'));
  (node.has(key) ? node[key] : node).fail(why.substr(why.find(':') + 2));
}

PlannerSettings loadPlanner(const ConfigNode& root) {
  PlannerSettings p;
  if (!root.has("planner")) return p;
  const ConfigNode node = root["planner"];
  std::vector<std::string> keys{"enabled", "planner", "time_limit", "seed", "stone_margin"};
  for (const auto& [key, field] : kPlannerLimits) keys.push_back(key);
  node.allowOnly(keys);
  p.enabled = node.boolean("enabled", false);
  p.planner = node.text("planner", p.planner);
  if (node.has("time_limit")) p.time_limit = node["time_limit"].positive(limits::kPlannerSeconds, "s");
  if (node.has("seed")) {
    const int seed = node["seed"].asInteger();
    if (seed < 0) node["seed"].fail("must not be negative");
    p.seed = static_cast<unsigned>(seed);
  }
  for (const auto& [key, field] : kPlannerLimits)
    if (node.has(key)) p.*field = node[key].positive();
  if (node.has("stone_margin")) {
    p.stone_margin = node["stone_margin"].nonNegative(limits::kCoordinate, "m");
    // The outer half band of a stone is its smoothed edge, not its top.
    if (p.stone_margin < 0.5 * kEdgeSmoothingWidth)
      node["stone_margin"].fail("must be at least " + quantityText(0.5 * kEdgeSmoothingWidth, "m") +
                                ": the outermost " + quantityText(0.5 * kEdgeSmoothingWidth, "m") +
                                " of a stone is its edge, smoothed down to the ground between the stones");
  }
  failIfInvalid(node, p.validate());
  return p;
}

/// Every stone must leave room for a foothold planner.stone_margin inside its edge.
void checkStoneMargin(const ConfigNode& root, const Scenario& s) {
  const auto* stones = dynamic_cast<const StonesTerrain*>(s.environment.terrain.get());
  if (stones == nullptr) return;
  const double margin = s.planner.stone_margin;
  for (std::size_t k = 0; k < stones->stones().size(); ++k) {
    if (stones->stones()[k].hasRoomFor(margin)) continue;
    const ConfigNode stone = root["environment"]["terrain"]["stones"][k];
    if (root.has("planner") && root["planner"].has("stone_margin"))
      root["planner"]["stone_margin"].fail(quantityText(margin, "m") + " leaves no room for a foothold on stone " +
                                           std::to_string(k) + " (" + stone.key() +
                                           "): a smaller margin, or a larger stone");
    stone.fail("the stone leaves no room for a foothold planner.stone_margin " + quantityText(margin, "m") +
               " inside its edge: a larger stone, or a smaller planner.stone_margin");
  }
}

Model loadModel(const ConfigNode& root) {
  if (!root.has("model")) return Model::centroidal;
  const std::string name = root["model"].asText();
  for (Model model : {Model::centroidal, Model::point_mass, Model::rigid_body})
    if (name == modelName(model)) return model;
  root["model"].fail("must be 'centroidal', 'point_mass' or 'rigid_body', not '" + name + "'");
  return Model::centroidal;
}

SolverOptions loadSolver(const ConfigNode& root) {
  SolverOptions s;
  if (!root.has("solver")) return s;
  const ConfigNode node = root["solver"];
  const ConfigNode plain = node.withoutMappings();
  plain.allowOnly({"name", "max_iterations", "tolerance", "time_limit", "hessian", "verbose", "warm_start"});
  // A mapping is one backend's section: numbers its adapter checks.
  for (const std::string& section : node.keys()) {
    if (plain.has(section)) continue;
    const ConfigNode entries = node[section];
    for (const std::string& key : entries.keys()) {
      const ConfigNode entry = entries[key];
      const SourceLocation at = entry.where();
      s.backend_settings.push_back({section, key, entry.asNumber(), at.file, at.line});
    }
  }
  s.name = node.text("name", s.name);
  if (node.has("max_iterations")) {
    s.max_iterations = node["max_iterations"].asInteger();
    if (s.max_iterations <= 0) node["max_iterations"].fail("must be positive");
  }
  if (node.has("tolerance")) s.tolerance = node["tolerance"].positive();
  if (node.has("time_limit")) s.time_limit = node["time_limit"].positive();
  if (node.has("hessian")) {
    const std::string h = node["hessian"].asText();
    if (h != "exact" && h != "limited-memory")
      node["hessian"].fail("must be 'exact' or 'limited-memory', not '" + h + "'");
    s.limited_memory = h == "limited-memory";
  }
  s.verbose = node.boolean("verbose", true);
  s.warm_start = node.text("warm_start", s.warm_start);
  failIfInvalid(node, s.validate());
  return s;
}

}  // namespace

std::string PlannerSettings::validate() const {
  if (!(time_limit > 0.0)) return "time_limit: must be positive";
  for (const auto& [key, field] : kPlannerLimits) {
    const double value = this->*field;
    if (!(value > 0.0) || !std::isfinite(value)) return std::string(key) + ": must be positive and finite";
  }
  if (step_reach_share > 1.0) return "step_reach_share: must be at most 1 (a share of the legs' reach)";
  return "";
}

double Gait::duration() const {
  double total = 0.0;
  for (const auto& phase : phases) total += phase->duration();
  return total;
}

int Gait::intervalCount() const {
  int n = 0;
  for (const auto& phase : phases) n += phase->intervalCount(dt);
  return n;
}

SourceLocation Scenario::where(const std::string& dotted_key) const {
  return source ? source->locate(dotted_key) : SourceLocation{file, 0};
}

Eigen::Vector3d Scenario::startCom() const {
  const double ground = environment.terrain->standingHeight(task.start.x(), task.start.y());
  return {task.start.x(), task.start.y(), ground + robot.nominal_height};
}

Eigen::Vector3d Scenario::goalCom() const {
  return {task.goal.x(), task.goal.y(), startCom().z()};
}

const char* modelName(Model model) {
  switch (model) {
    case Model::point_mass:
      return "point_mass";
    case Model::rigid_body:
      return "rigid_body";
    case Model::centroidal:
      break;
  }
  return "centroidal";
}

int knotStateSize(Model model) {
  switch (model) {
    case Model::point_mass:
      return 6;
    case Model::rigid_body:
      return 12;
    case Model::centroidal:
      break;
  }
  return 9;
}

Scenario parseScenario(const ConfigNode& root) {
  root.allowOnly({"name", "model", "robot", "environment", "task", "gait", "weights", "planner", "solver",
                  "simulation", "plugins"});
  Scenario s;
  s.file = root.file();
  s.source = std::make_shared<const ConfigNode>(root);
  s.name = root.text("name", printableUtf8(fileStem(root.file())));  // the name goes into JSON
  s.model = loadModel(root);
  if (root.has("plugins")) {
    const ConfigNode list = root["plugins"];
    for (std::size_t i = 0; i < list.size(); ++i) {
      std::string path = list[i].asText();
      if (!path.empty() && path[0] != '/') path = root.directory() + "/" + path;
      s.plugins.push_back(path);
    }
  }
  const ConfigNode robot = root["robot"];
  if (robot.isMap() && robot.has("urdf")) {
    const auto keys = std::make_shared<UrdfRobot>(loadUrdfRobotKeys(robot));
    // μ shapes the derived max_normal_force: the environment comes first.
    s.environment = loadEnvironment(root);
    auto derived = std::make_shared<DerivedRobot>();
    s.robot = deriveRobot(*keys, s.environment.friction, robot, *derived);
    loadSwingHeight(robot, s.robot);
    loadSwing(robot, s.robot);
    s.urdf_robot = keys;
    s.derived_robot = derived;
  } else {
    s.robot = loadRobot(robot);
    if (s.model == Model::rigid_body && !s.robot.inertia)
      robot.fail("model rigid_body needs robot.inertia: [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m²)");
    s.environment = loadEnvironment(root);
  }
  s.task = loadTask(root, s.robot);
  (void)root["gait"];  // required: its contents are the phases layer's to read
  s.weights = loadWeights(root);
  s.planner = loadPlanner(root);
  s.solver = loadSolver(root);
  s.simulation = loadSimulation(root);
  checkStoneMargin(root, s);
  // The NLP alone knows no gap and no region: only the pass keeps feet and
  // body out. Without it the CoM reference stays at the start's height, so
  // ground that rises or falls is followed only by the pass too.
  if (!s.planner.enabled) {
    const std::string enable = ", which is off: set planner.enabled: true";
    const std::string& type = s.environment.terrain->type();
    if (s.environment.terrain->refusesFootholds())
      root["environment"]["terrain"].fail((type == "stones" ? std::string("stepping stones keep feet off the ground "
                                                                          "between them")
                                                            : "a " + type + " keeps feet off its ground") +
                                          " only through the terrain pass" + enable);
    if (!s.environment.terrain->isLevel())
      root["environment"]["terrain"].fail("a " + type +
                                          " terrain lifts the body's reference off the start's height only through "
                                          "the terrain pass" + enable + ", or plan on level ground");
    if (!s.environment.no_go.empty())
      root["environment"]["no_go"].fail("no-go regions are kept clear only by the terrain pass" + enable);
  }
  return s;
}

void checkMovingStart(const Scenario& s) {
  if (!s.source) return;
  const ConfigNode task = (*s.source)["task"];
  const double dt = s.gait.dt;
  const int N = s.gait.intervalCount();
  const int first = wholeIntervals(s.task.start_time, dt);
  if (s.task.start_time > 0.0 && first < 0)
    task["start_time"].fail(quantityText(s.task.start_time, "s") + " is not a whole multiple of dt = " +
                            quantityText(dt, "s"));
  if (first >= N)
    task["start_time"].fail(quantityText(s.task.start_time, "s") + " is not before the end of the " +
                            quantityText(s.gait.duration(), "s") + " horizon");
  if (s.task.start_time > 0.0 && s.planner.enabled)
    task["start_time"].fail("a plan that starts part-way needs planner.enabled: false");
  if (s.task.start_time > 0.0 && s.gait.optimizesDurations())
    task["start_time"].fail("gait.optimize_durations plans the whole horizon; a plan that starts part-way keeps "
                            "the written durations");
  if (s.task.stance_feet.empty()) return;
  // The contact set at t_0 is the one of the phase that holds its first interval.
  std::vector<int> legs;
  double end = 0.0;
  for (const auto& phase : s.gait.phases) {
    end += phase->duration();
    if (end > (first + 0.5) * dt) {
      legs = phase->contactLegs(s.robot.legCount());
      break;
    }
  }
  for (const auto& [leg, foot] : s.task.stance_feet) {
    const std::string& name = s.robot.legs[static_cast<std::size_t>(leg)].name;
    const ConfigNode node = task["stance_feet"][name];
    if (std::find(legs.begin(), legs.end(), leg) == legs.end())
      node.fail("leg " + name + " is not in contact at t_0 = " + quantityText(first * dt, "s"));
    const double ground = s.environment.terrain->height(foot.x(), foot.y());
    if (std::abs(foot.z() - ground) > 1e-4)
      node.fail("the foot must be on the terrain: z = " + quantityText(foot.z(), "m") + ", the ground is at " +
                quantityText(ground, "m"));
  }
}

namespace {

/// simulation.pushes: the plant applies each over its exact window, so one
/// acts unless it lies wholly outside the plan's [t_0, T].
void checkSimulatedPushesAct(const Scenario& s) {
  if (s.simulation.pushes.empty() || !s.source) return;
  const std::vector<ConfigNode> nodes = pushNodes((*s.source)["simulation"]["pushes"]);
  const double t0 = s.task.start_time, T = s.gait.duration();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ExternalPush& push = s.simulation.pushes[i];
    if (push.start >= T)
      nodes[i]["start"].fail("the push starts at " + quantityText(push.start, "s") + ", at or after the end T = " +
                             quantityText(T, "s") + " of the plan: it would do nothing");
    if (push.start + push.duration <= t0)
      nodes[i]["duration"].fail("the push from " + quantityText(push.start, "s") + " to " +
                                quantityText(push.start + push.duration, "s") + " ends by the plan's start t_0 = " +
                                quantityText(t0, "s") + ": it would do nothing");
  }
}

}  // namespace

void checkPushesAct(const Scenario& s) {
  checkSimulatedPushesAct(s);
  if (s.environment.external_forces.empty() || !s.source) return;
  const std::vector<ConfigNode> nodes = pushNodes((*s.source)["environment"]["external_force"]);
  const int N = s.gait.intervalCount();
  const double dt = s.gait.dt;
  const double last = (N - 0.5) * dt;  // the midpoint of the last interval
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ExternalPush& push = s.environment.external_forces[i];
    // The active midpoints (k + ½)Δt form a run; the first one at or after
    // start is within one interval of start/Δt − ½.
    const double first = std::floor(push.start / dt - 0.5);
    const int k0 = static_cast<int>(std::clamp(first, 0.0, static_cast<double>(N - 1)));
    bool acts = false;
    for (int k = k0; k <= std::min(N - 1, k0 + 2); ++k) acts = acts || push.actsAt((k + 0.5) * dt);
    if (acts) continue;
    if (push.start > last)
      nodes[i]["start"].fail("the push starts at " + quantityText(push.start, "s") +
                             ", after the last interval of the " + quantityText(s.gait.duration(), "s") +
                             " horizon (each acts at its midpoint): it would do nothing");
    nodes[i]["duration"].fail("the push from " + quantityText(push.start, "s") + " to " +
                              quantityText(push.start + push.duration, "s") +
                              " covers no interval midpoint of the horizon (dt " + quantityText(dt, "s") +
                              "): it would do nothing");
  }
}

void applyOverrides(ConfigNode& root, const std::vector<std::string>& overrides) {
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError({"--set " + printableUtf8(item), 0}, "", "expected key=value");
    root.override(item.substr(0, eq), item.substr(eq + 1));
  }
}

ConfigNode readScenarioFile(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigNode root = ConfigNode::loadFile(path);
  applyOverrides(root, overrides);
  return root;
}

}  // namespace kleg
