#include "kleg/tools/simulate/simulation_plan.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "kleg/core/input/error.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/output/joint_space_plan.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg::simulate {

namespace {

using nlohmann::json;

/// Reads one solution's keys, each refusal naming the file and the key.
class PlanReader {
 public:
  explicit PlanReader(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(SourceLocation{path_, 0}, key, message);
  }

  const json& member(const json& object, const std::string& name, const std::string& key) const {
    if (!object.is_object() || !object.contains(name)) fail(key, "missing");
    return object.at(name);
  }

  double number(const json& value, const std::string& key) const {
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail(key, "must be a finite number");
    return value.get<double>();
  }

  std::string text(const json& value, const std::string& key) const {
    if (!value.is_string()) fail(key, "must be a string");
    return value.get<std::string>();
  }

  /// A list of `size` numbers (any size when `size` is negative).
  std::vector<double> numbers(const json& value, const std::string& key, long size) const {
    if (!value.is_array() || (size >= 0 && static_cast<long>(value.size()) != size))
      fail(key, size >= 0 ? "must be a list of " + std::to_string(size) + " numbers" : "must be a list of numbers");
    std::vector<double> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) out.push_back(number(value[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  /// `rows` rows of `columns` numbers each.
  std::vector<std::vector<double>> rows(const json& value, const std::string& key, long rows, long columns) const {
    if (!value.is_array() || static_cast<long>(value.size()) != rows)
      fail(key, "must have " + std::to_string(rows) + " rows");
    std::vector<std::vector<double>> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i)
      out.push_back(numbers(value[i], key + "[" + std::to_string(i) + "]", columns));
    return out;
  }

  template <std::size_t n>
  std::vector<std::array<double, n>> fixedRows(const json& value, const std::string& key, long count) const {
    std::vector<std::array<double, n>> out;
    for (const auto& row : rows(value, key, count, n)) {
      std::array<double, n> fixed{};
      std::copy(row.begin(), row.end(), fixed.begin());
      out.push_back(fixed);
    }
    return out;
  }

 private:
  std::string path_;
};

}  // namespace

SimulationPlan readSimulationPlan(const std::string& path) {
  const InputFile file = readInputFile(path, limits::kSolutionBytes);
  if (!file.problem.empty()) throw InputError(SourceLocation{path, 0}, "", path + " " + file.problem);
  const PlanReader read(path);
  const json root = json::parse(file.text, nullptr, false);
  if (root.is_discarded() || !root.is_object()) read.fail("", "not a solution.json: not a JSON object");

  SimulationPlan plan;
  plan.path = path;
  if (!root.contains("joints"))
    read.fail("joints", "missing: the plan is of a centroidal robot written by hand, with no URDF to simulate "
                        "(a robot given by robot.urdf has one)");
  const json& joints = root.at("joints");
  const json& robot = read.member(root, "robot", "robot");
  plan.urdf = read.text(read.member(robot, "urdf", "robot.urdf"), "robot.urdf");
  plan.urdf_sha256 = read.text(read.member(robot, "sha256", "robot.sha256"), "robot.sha256");
  plan.nominal_height = read.number(read.member(robot, "nominal_height", "robot.nominal_height"), "robot.nominal_height");
  if (!(plan.nominal_height > 0.0)) read.fail("robot.nominal_height", "must be positive");
  plan.terrain = read.text(read.member(read.member(root, "terrain", "terrain"), "type", "terrain.type"), "terrain.type");
  const json& terrain = root.at("terrain");
  if (terrain.contains("levels")) {
    const json& levels = terrain.at("levels");
    plan.ground.edges = read.numbers(read.member(levels, "edges", "terrain.levels.edges"), "terrain.levels.edges", -1);
    const long pieces = static_cast<long>(plan.ground.edges.size()) + 1;
    plan.ground.heights =
        read.numbers(read.member(levels, "heights", "terrain.levels.heights"), "terrain.levels.heights", pieces);
    for (std::size_t k = 1; k < plan.ground.edges.size(); ++k)
      if (!(plan.ground.edges[k] > plan.ground.edges[k - 1]))
        read.fail("terrain.levels.edges[" + std::to_string(k) + "]", "must increase");
  }
  plan.friction = read.number(read.member(root, "friction", "friction"), "friction");
  plan.mass = read.number(read.member(root, "mass", "mass"), "mass");
  const std::vector<double> gravity = read.numbers(read.member(root, "gravity", "gravity"), "gravity", 3);
  std::copy(gravity.begin(), gravity.end(), plan.gravity.begin());

  const json& legs = read.member(robot, "legs", "robot.legs");
  if (!legs.is_array() || legs.empty()) read.fail("robot.legs", "must be a list of legs");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string key = "robot.legs[" + std::to_string(i) + "]";
    SimulatedLeg leg;
    leg.name = read.text(read.member(legs[i], "name", key + ".name"), key + ".name");
    leg.frame = read.text(read.member(legs[i], "frame", key + ".frame"), key + ".frame");
    leg.foot_radius = read.number(read.member(legs[i], "foot_radius", key + ".foot_radius"), key + ".foot_radius");
    if (leg.foot_radius < 0.0) read.fail(key + ".foot_radius", "must not be negative");
    const json& limit = read.member(legs[i], "max_normal_force", key + ".max_normal_force");
    if (!limit.is_null()) {
      leg.max_normal_force = read.number(limit, key + ".max_normal_force");
      if (!(leg.max_normal_force > 0.0)) read.fail(key + ".max_normal_force", "must be positive or null");
    }
    plan.legs.push_back(leg);
  }
  const long legs_count = static_cast<long>(plan.legs.size());

  plan.time = read.numbers(read.member(root, "time", "time"), "time", -1);
  const long knots = static_cast<long>(plan.time.size());
  if (knots < 2) read.fail("time", "must have at least 2 knots");
  for (long i = 0; i + 1 < knots; ++i)
    if (!(plan.time[i + 1] > plan.time[i])) read.fail("time[" + std::to_string(i + 1) + "]", "must increase");

  const json& names = read.member(joints, "names", "joints.names");
  if (!names.is_array() || names.empty()) read.fail("joints.names", "must be a list of joint names");
  for (std::size_t j = 0; j < names.size(); ++j)
    plan.joints.push_back(read.text(names[j], "joints.names[" + std::to_string(j) + "]"));
  const long nj = static_cast<long>(plan.joints.size());
  plan.effort = read.numbers(read.member(joints, "effort", "joints.effort"), "joints.effort", nj);
  plan.q = read.rows(read.member(joints, "q", "joints.q"), "joints.q", knots, nj);
  plan.dq = read.rows(read.member(joints, "dq", "joints.dq"), "joints.dq", knots, nj);
  plan.tau = read.rows(read.member(joints, "tau", "joints.tau"), "joints.tau", knots - 1, nj);
  plan.base = read.fixedRows<7>(read.member(joints, "base", "joints.base"), "joints.base", knots);
  plan.com = read.fixedRows<3>(read.member(root, "com", "com"), "com", knots);

  const json& contact = read.member(root, "contact", "contact");
  if (!contact.is_array() || static_cast<long>(contact.size()) != knots - 1)
    read.fail("contact", "must have " + std::to_string(knots - 1) + " rows");
  for (std::size_t i = 0; i < contact.size(); ++i) {
    const std::string key = "contact[" + std::to_string(i) + "]";
    if (!contact[i].is_array() || static_cast<long>(contact[i].size()) != legs_count)
      read.fail(key, "must have " + std::to_string(legs_count) + " flags");
    std::vector<bool> row;
    for (const json& flag : contact[i]) {
      if (!flag.is_boolean()) read.fail(key, "must hold true or false");
      row.push_back(flag.get<bool>());
    }
    plan.contact.push_back(row);
  }
  const json& force = read.member(root, "force", "force");
  if (!force.is_array() || static_cast<long>(force.size()) != knots - 1)
    read.fail("force", "must have " + std::to_string(knots - 1) + " rows");
  for (std::size_t i = 0; i < force.size(); ++i)
    plan.force.push_back(read.fixedRows<3>(force[i], "force[" + std::to_string(i) + "]", legs_count));
  return plan;
}

namespace {

std::array<double, 3> array3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::vector<double> values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

SimulationPlan simulationPlanOf(const Scenario& scenario, const Plan& plan, const JointSpacePlan& joints) {
  if (!scenario.derived_robot) throw std::invalid_argument(scenario.file + ": robot.urdf: the robot has no URDF");
  const DerivedRobot& robot = *scenario.derived_robot;
  SimulationPlan out;
  out.path = scenario.file;
  out.urdf = robot.urdf_path;
  out.urdf_sha256 = robot.urdf_sha256;
  out.terrain = scenario.environment.terrain->type();
  if (const std::optional<LevelPieces> pieces = levelPiecesOf(*scenario.environment.terrain)) out.ground = *pieces;
  out.friction = scenario.environment.friction;
  out.gravity = array3(scenario.environment.gravityVector());
  out.mass = robot.mass;
  out.nominal_height = robot.nominal_height;
  for (const DerivedLeg& leg : robot.legs)
    out.legs.push_back({leg.name, leg.frame, leg.foot_radius,
                        std::isfinite(leg.max_normal_force) ? leg.max_normal_force : 0.0});
  out.time = plan.time;
  out.joints = joints.names;
  for (Eigen::Index j = 0; j < joints.effort.size(); ++j)
    out.effort.push_back(std::isfinite(joints.effort[j]) ? joints.effort[j] : 0.0);  // none: no limit
  for (const Eigen::VectorXd& q : joints.q) out.q.push_back(values(q));
  for (const Eigen::VectorXd& dq : joints.dq) out.dq.push_back(values(dq));
  for (const Eigen::VectorXd& tau : joints.tau) out.tau.push_back(values(tau));
  for (const Vector7d& base : joints.base)
    out.base.push_back({base[0], base[1], base[2], base[3], base[4], base[5], base[6]});
  for (const Eigen::Vector3d& c : plan.com) out.com.push_back(array3(c));
  out.contact = plan.contact;
  for (const auto& forces : plan.force) {
    std::vector<std::array<double, 3>> row;
    for (const Eigen::Vector3d& f : forces) row.push_back(array3(f));
    out.force.push_back(row);
  }
  return out;
}

}  // namespace kleg::simulate
