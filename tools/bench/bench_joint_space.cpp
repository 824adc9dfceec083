/// Benchmark of the plan in joint space beside the solve it follows:
///   kleg_bench_joint_space [SCENARIO.yaml] [--repeats R] [--solver NAME] [--set key=value …]
/// A Go2 (example-robot-data's URDF and its SRDF stand) trots the scenario
/// (default quadruped_trot.yaml): its mass, inertia, nominal height and legs'
/// nominal feet are the Go2's at the stand, its legs LF, RF, LH, RH on the
/// feet FL, FR, RL, RR. Each of R runs solves the plan and turns it into
/// joint space (reading the URDF included, as kleg plan does); it prints
/// the medians of both times, their ratio and the pass's checks.
/// The target: the pass takes no longer than the solve.

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/frames.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/output/joint_space_plan.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/tools/robot/joint_space_pass.h"
#include "kleg/tools/robot/pinocchio_robot.h"
#include "bench_command_line.h"
#include "bench_statistics.h"

namespace {

constexpr const char* kAbout =
    "The joint-space pass on the Go2: the solve, the robot's derivation and the IK, "
    "medians.";
/// The Go2's reach box half-widths [m]: within what its legs reach from the
/// stand (thigh and calf 0.213 m each), so that the IK meets every foothold.
const Eigen::Vector3d kGo2Range(0.08, 0.05, 0.05);

kleg::UrdfRobot go2() {
  const std::string dir = std::string(KLEG_ROBOTS_DIR) + "/go2_description";
  kleg::UrdfRobot robot;
  robot.urdf = dir + "/urdf/go2.urdf";
  robot.srdf = dir + "/srdf/go2.srdf";
  robot.srdf_config = "standing";
  for (const auto& [leg, foot] : {std::pair{"LF", "FL_foot"}, {"RF", "FR_foot"}, {"LH", "RL_foot"}, {"RH", "RR_foot"}})
    robot.legs.push_back({leg, foot, {}, {}, {}});
  return robot;
}

/// The scenario's robot replaced by the Go2 at its stand, as a robot from its
/// URDF is derived: m, I_b about c_s, nominal = contact point − c_s, nominal height.
void becomeGo2(kleg::Scenario& scenario, const kleg::UrdfRobot& urdf) {
  const kleg::PinocchioRobot robot = kleg::loadPinocchioRobot(urdf);
  pinocchio::Data data(robot.model);
  const Eigen::Vector3d c_s = pinocchio::centerOfMass(robot.model, data, robot.q_stand, false);
  pinocchio::updateFramePlacements(robot.model, data);
  pinocchio::ccrba(robot.model, data, robot.q_stand, Eigen::VectorXd::Zero(robot.model.nv));
  scenario.robot.mass = data.mass[0];
  scenario.robot.inertia = data.Ig.inertia().matrix();
  double foot_height = 0.0;
  for (std::size_t l = 0; l < robot.legs.size(); ++l) {
    const Eigen::Vector3d contact = data.oMf[robot.legs[l].foot].translation();
    scenario.robot.legs[l].nominal = contact - c_s;
    scenario.robot.legs[l].range = kGo2Range;
    foot_height += contact.z() / static_cast<double>(robot.legs.size());
  }
  scenario.robot.nominal_height = c_s.z() - foot_height;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::string solver_name;
  std::vector<std::string> overrides;
  int repeats = 5;
  kleg::bench::CommandLine command_line("kleg_bench_joint_space", kAbout);
  command_line.scenario(scenario_path).repeats(repeats).solver(solver_name).overrides(overrides);
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  try {
    const kleg::UrdfRobot urdf = go2();
    auto scenario = std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(scenario_path, overrides));
    if (scenario->robot.legCount() != 4) throw std::runtime_error("the Go2 needs a scenario with four legs");
    becomeGo2(*scenario, urdf);
    if (!solver_name.empty()) scenario->solver.name = solver_name;
    const kleg::PlanningProblem pp = kleg::assemble(scenario);
    const std::unique_ptr<kleg::Solver> solver = kleg::makeSolver(scenario->solver.name);
    if (!solver) throw std::runtime_error("unknown solver " + scenario->solver.name);

    std::vector<double> solve_seconds, read_seconds, pass_seconds;
    kleg::SolverResult result;
    kleg::JointSpacePlan joints;
    for (int r = 0; r < repeats; ++r) {
      kleg::SolverOptions options = scenario->solver;
      options.verbose = false;
      result = solver->solve(pp.problem, options);
      solve_seconds.push_back(result.seconds);
      const kleg::Plan plan = kleg::extractPlan(pp, result.x);
      const auto start = std::chrono::steady_clock::now();
      const kleg::PinocchioRobot robot = kleg::loadPinocchioRobot(urdf);
      const double read = seconds(start);
      joints = kleg::planInJointSpace(robot, plan, kleg::jointSpaceOptions(pp));
      read_seconds.push_back(read);
      pass_seconds.push_back(seconds(start));
    }
    const double solve = kleg::bench::median(solve_seconds), pass = kleg::bench::median(pass_seconds);
    const double read = kleg::bench::median(read_seconds);
    std::printf("kleg_bench_joint_space %s as a Go2 (%.2f kg, nominal height %.3f m), %s, %d knots, medians of %d runs\n",
                scenario_path.c_str(), scenario->robot.mass, scenario->robot.nominal_height, scenario->solver.name.c_str(),
                pp.layout.knot_count, repeats);
    std::printf("  solve %.4f s (%d iterations, %s)\n", solve, result.iterations, kleg::statusName(result.status));
    std::printf("  joint space %.4f s: reading the URDF %.4f s, the pass %.1f us per knot; %.3f of the solve's time\n",
                pass, read, 1e6 * (pass - read) / pp.layout.knot_count, pass / std::max(solve, 1e-12));
    std::printf("%s", kleg::jointSpaceSummary(joints, kleg::checkJointSpace(joints)).c_str());
    std::fflush(stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", scenario_path.c_str(), e.what());
    return 2;
  }
  return 0;
}
