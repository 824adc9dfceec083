#include "kleg/tools/simulate/mujoco_plant.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <type_traits>

#include "kleg/core/output/plan.h"
#include "kleg/core/terrain/terrain.h"
#include "kleg/replan/replanner.h"
#include "kleg/tools/robot/joint_space_pass.h"

namespace kleg::simulate {

namespace {

/// Knots [from, to] of `plan` and the intervals between them.
Plan knotsOf(const Plan& plan, int from, int to) {
  const auto a = static_cast<std::size_t>(from), b = static_cast<std::size_t>(to);
  const auto knots = [&](const auto& v) { return std::decay_t<decltype(v)>(v.begin() + a, v.begin() + b + 1); };
  const auto intervals = [&](const auto& v) { return std::decay_t<decltype(v)>(v.begin() + a, v.begin() + b); };
  Plan out;
  out.time = knots(plan.time);
  out.step = intervals(plan.step);
  out.com = knots(plan.com);
  out.lin_mom = knots(plan.lin_mom);
  out.ang_mom = knots(plan.ang_mom);
  if (!plan.orientation.empty()) out.orientation = knots(plan.orientation);
  out.contact = intervals(plan.contact);
  out.force = intervals(plan.force);
  out.foot = intervals(plan.foot);
  out.external_force = intervals(plan.external_force);
  for (std::size_t leg = 0; leg < plan.final_foot.size(); ++leg) out.final_foot.push_back(footAtKnot(plan, b, leg));
  return out;
}

/// (roll, pitch, yaw) of R = R_z(ψ) R_y(ϑ) R_x(φ) (docs/model.md).
Eigen::Vector3d eulerAngles(const std::array<double, 7>& base) {
  const Eigen::Matrix3d R = Eigen::Quaterniond(base[6], base[3], base[4], base[5]).normalized().toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Vector3d vector3(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

std::string mpcPlantFault(const Scenario& scenario) {
  if (!scenario.urdf_robot || !scenario.derived_robot)
    return "robot.urdf: missing: MuJoCo simulates a robot read from its URDF, and this robot is written by hand";
  if (const std::string type = scenario.environment.terrain->type(); type != "flat")
    return "terrain.type: " + type + ": the simulated ground is a plane, only flat terrain is simulated";
  return "";
}

MujocoPlant::MujocoPlant(std::shared_ptr<const Scenario> scenario, const SimulateOptions& options)
    : scenario_(std::move(scenario)), options_(options), pass_(std::make_unique<JointSpacePass>(*scenario_->urdf_robot)) {}

MujocoPlant::~MujocoPlant() = default;

SimulationPlan MujocoPlant::tickPlan(const WindowSolve& plan, int interval, int intervals) {
  const auto start = std::chrono::steady_clock::now();
  const PlanningProblem& problem = *plan.problem;
  const Plan whole = extractPlan(problem, plan.result.x);
  const int last = static_cast<int>(whole.contact.size());
  const int to = std::min(last, interval + intervals + 1);  // the knot after: the velocities of the last tracked one
  JointSpaceOptions options = jointSpaceOptions(problem);
  options.heading.assign(options.heading.begin() + interval, options.heading.begin() + to + 1);
  if (to < last) options.final_rest = false;  // v at the cut knot: its interval's, unused
  Plan knots = knotsOf(whole, interval, to);
  // A window leaves c^z free (no cost, no final value): started from the
  // measured height it keeps it, and the height the legs lose at each
  // touchdown would add up until the reach box cannot be met. The
  // controller holds the first plan's height instead.
  for (std::size_t k = 0; k < knots.com.size(); ++k) {
    const std::size_t at = static_cast<std::size_t>(plan.first - first_knot_ + interval) + k;
    if (!height_.empty() && at < height_.size()) knots.com[k].z() = height_[at];
  }
  SimulationPlan out = simulationPlanOf(*scenario_, knots, (*pass_)(knots, options));
  pass_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

BodyState MujocoPlant::measured() const {
  const CentroidalState c = simulator_->centroidal();
  BodyState state;
  state.com = vector3(c.com);
  state.lin_mom = vector3(c.lin_mom);
  state.ang_mom = vector3(c.ang_mom);
  state.orientation = eulerAngles(c.base);
  return state;
}

BodyState MujocoPlant::begin(const WindowSolve& first_plan, const BodyState&) {
  first_knot_ = first_plan.first;
  for (const Eigen::Vector3d& c : extractPlan(*first_plan.problem, first_plan.result.x).com) height_.push_back(c.z());
  first_ = tickPlan(first_plan, 0, 1);
  options_.validate(first_);
  simulator_ = std::make_unique<Simulator>(first_, scenario_->derived_robot->urdf_path, options_);
  simulator_->begin();
  return measured();
}

BodyState MujocoPlant::advance(const WindowSolve& plan, int interval, int intervals, const PlantInput&, double,
                               double, const std::vector<ExternalPush>& forces) {
  followed_.push_back(tickPlan(plan, interval, intervals));
  // A plan held past its window's end (a failed solve) repeats its last interval.
  const int available = followed_.back().intervals();
  for (int i = 0; i < intervals && !simulator_->fell(); ++i)
    simulator_->track(followed_.back(), std::min(i, available - 1), forces);
  if (followed_.size() > 1) followed_.pop_front();  // the simulator has let go of it
  return measured();
}

std::optional<Eigen::Vector3d> MujocoPlant::standingFoot(int leg) const {
  const std::array<double, 3> p = simulator_->contactPoint(leg);
  return Eigen::Vector3d(p[0], p[1], 0.0);
}

std::string MujocoPlant::fall() const { return simulator_ ? simulator_->fallReason() : std::string(); }

SimulationRun MujocoPlant::finish() { return simulator_->finish(); }

}  // namespace kleg::simulate
