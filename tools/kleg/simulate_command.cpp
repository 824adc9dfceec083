/// `kleg simulate`: a plan run on the simulated robot (docs/simulate.md).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command_options.h"
#include "commands.h"
#include "kleg/core/input/error.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/input/sha256.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/tools/session/figures.h"
#include "robot_files.h"

#ifdef KLEG_WITH_SIMULATE
#include "kleg/tools/simulate/simulate_module.h"
#endif

namespace kleg::cli {

namespace fs = std::filesystem;

namespace {

struct SimulateArguments {
  std::string solution;
  std::string out;  ///< default: the folder simulate beside the solution
  double rate = 1000.0;
  std::optional<double> friction;
  std::string controller = "wbc";
  bool plots = true;
};

#ifdef KLEG_WITH_SIMULATE
/// robot.urdf as a file that exists and is the one the plan was made for,
/// else InputError at robot.urdf or robot.sha256: the joint torques of a
/// plan hold only for the masses and the links it was derived from.
std::string urdfFile(const simulate::SimulationPlan& plan) {
  const SourceLocation where{plan.path, 0};
  std::string problem;
  const std::string path = urdfLocation(plan.path, plan.urdf, problem);
  std::error_code error;
  if (path.empty()) throw InputError(where, "robot.urdf", plan.urdf + ": " + problem);
  if (!fs::is_regular_file(path, error)) throw InputError(where, "robot.urdf", path + " does not exist");
  const InputFile urdf = readInputFile(path, limits::kRobotFileBytes);
  if (!urdf.problem.empty()) throw InputError(where, "robot.urdf", path + " " + urdf.problem);
  if (const std::string found = sha256Hex(urdf.text); found != plan.urdf_sha256)
    throw InputError(where, "robot.sha256",
                     path + " is not the URDF the plan was made for (SHA-256 " + found.substr(0, 12) +
                         "…, the plan's " + plan.urdf_sha256.substr(0, 12) + "…): plan again with it");
  return path;
}

int runSimulate(const SimulateArguments& arguments) {
  const std::string out = arguments.out.empty()
                              ? (fs::path(arguments.solution).parent_path() / "simulate").string()
                              : arguments.out;
  const simulate::SimulateModule& simulator = simulate::simulateModule();
  const simulate::SimulationPlan plan = simulator.read_simulation_plan(arguments.solution);
  simulate::SimulateOptions options;
  options.rate = arguments.rate;
  options.friction = arguments.friction;
  options.controller =
      arguments.controller == "pd" ? simulate::Controller::kJointPd : simulate::Controller::kWholeBody;
  simulator.validate_options(options, plan);
  const std::string urdf = urdfFile(plan);
  checkOutputFolder(out);
  checkHoldsNoInput(out, {arguments.solution, urdf});
  std::printf("kleg simulate %s: %zu joints, %zu legs, %d intervals, %.4g Hz, %s\n", arguments.solution.c_str(),
              plan.joints.size(), plan.legs.size(), plan.intervals(), options.rate,
              options.controller == simulate::Controller::kWholeBody ? "whole-body QP" : "joint PD baseline");
  std::fflush(stdout);
  const simulate::SimulationRun run = simulator.simulate_plan(plan, urdf, options);
  OutputFolder folder(out);
  folder.write("simulate.csv", simulator.simulation_csv(plan, run));
  folder.write("simulate.json", simulator.simulation_json(plan, run, options));
  std::fputs(simulator.simulation_summary_text(plan, run).c_str(), stdout);
  if (arguments.plots)
    session::drawFigures(folder, {"simulate", folder.staging(), "--solution", arguments.solution},
                         session::Deadline());
  for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  return run.summary.fell ? kNotConverged : kConverged;
}
#else
int runSimulate(const SimulateArguments&) {
  std::cerr << "kleg: simulate: this kleg was built without MuJoCo: run tools/install-deps.sh "
               "(it installs MuJoCo into .venv) and build again with KLEG_WITH_MUJOCO\n";
  return kBadInput;
}
#endif

}  // namespace

Command addSimulateCommand(CLI::App& kleg) {
  auto simulate = std::make_shared<SimulateArguments>();
  CLI::App* command =
      kleg.add_subcommand("simulate", "run a plan on the robot simulated in MuJoCo, tracked by a whole-body QP or joint PD");
  command->add_option("solution", simulate->solution, "solution.json of a robot from its URDF")
      ->required()
      ->check(CLI::ExistingFile)
      ->type_name("FILE");
  command->add_option("--out", simulate->out, "output folder (default: simulate beside the solution)")
      ->type_name("DIR");
  command->add_option("--rate", simulate->rate, "simulation steps per second; 1/rate divides the plan's dt")
      ->type_name("HZ")
      ->default_val(1000);
  command->add_option("--friction", simulate->friction, "the ground's friction coefficient (default: the plan's)")
      ->type_name("MU");
  command->add_option("--controller", simulate->controller, "wbc: the whole-body QP; pd: the joint PD baseline")
      ->type_name("NAME")
      ->check(CLI::Validator(
          [](std::string& name) {
            return name == "wbc" || name == "pd" ? std::string() : name + " is not a controller: must be wbc or pd";
          },
          ""))
      ->default_val("wbc");
  command->add_flag_callback("--no-plots", [simulate] { simulate->plots = false; }, "skip the figure");
  return {command, [simulate] { return runSimulate(*simulate); }};
}

}  // namespace kleg::cli
