/// `kleg mpc`: the closed loop of receding-horizon replanning, its record
/// (mpc.csv), its summary (mpc.json) and the progress on the console.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>

#include "command_options.h"
#include "commands.h"
#include "kleg/core/output/csv_field.h"
#include "kleg/replan/closed_loop.h"
#include "kleg/replan/freed_memory.h"

#ifdef KLEG_WITH_SIMULATE
#include "kleg/tools/simulate/simulate_module.h"
#endif

namespace kleg::cli {
namespace {

/// The q-quantile of `values` (nearest rank) [same unit].
double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

void vectorColumns(std::ostringstream& csv, const Eigen::Vector3d& v) {
  csv << ',' << v.x() << ',' << v.y() << ',' << v.z();
}

std::string csvText(const Scenario& s, const ClosedLoopRun& run) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "time,solve_seconds,setup_seconds,iterations,status,warm,assembled,missed_deadline,held,"
         "com_x,com_y,com_z,lin_mom_x,lin_mom_y,lin_mom_z,ang_mom_x,ang_mom_y,ang_mom_z,"
         "roll,pitch,yaw,planned_com_x,planned_com_y,planned_com_z,open_loop_com_x,open_loop_com_y,open_loop_com_z";
  for (const Leg& leg : s.robot.legs)
    for (const char* column : {"contact", "fx", "fy", "fz", "sx", "sy", "sz"})
      csv << ',' << csvField(leg.name + '_' + column);
  csv << ",external_x,external_y,external_z,push_x,push_y,push_z\n";
  for (std::size_t k = 0; k < run.ticks.size(); ++k) {
    const TickRecord& t = run.ticks[k];
    csv << t.time << ',' << t.solve_seconds << ',' << t.setup_seconds << ',' << t.iterations << ','
        << csvField(statusName(t.status)) << ',' << t.warm << ',' << t.assembled << ',' << t.missed_deadline << ','
        << t.held;
    vectorColumns(csv, t.state.com);
    vectorColumns(csv, t.state.lin_mom);
    vectorColumns(csv, t.state.ang_mom);
    vectorColumns(csv, t.state.orientation);
    vectorColumns(csv, t.planned_com);
    vectorColumns(csv, k < run.open_loop.size() ? run.open_loop[k].com : run.open_loop.back().com);
    for (std::size_t leg = 0; leg < t.input.contact.size(); ++leg) {
      csv << ',' << t.input.contact[leg];
      vectorColumns(csv, t.input.force[leg]);
      vectorColumns(csv, t.input.foothold[leg]);
    }
    vectorColumns(csv, t.input.external);
    vectorColumns(csv, t.push);
    csv << '\n';
  }
  return csv.str();
}

/// The number an option's text reads as, else none.
std::optional<double> optionNumber(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size()) return std::nullopt;
  return value;
}

/// One line naming the option and its value as written.
int refuse(const char* option, const std::string& text, const std::string& why) {
  std::cerr << "kleg: mpc: " << option << " " << text << ": " << why << "\n";
  return kBadInput;
}

/// What the closed loop's ticks add up to.
struct LoopFigures {
  std::vector<double> solve, setup;  ///< [s] per solved tick
  double mean_warm_iterations = 0.0;
  double worst = 0.0;        ///< largest |c − c_plan| [m]
  double final_error = 0.0;  ///< of the closed loop, to the goal [m]
  double open_error = 0.0;   ///< of the open-loop replay [m]
  double open_drift = 0.0;   ///< largest drift of the replay from the plan [m]
  double achieved_rate = 0.0;
  int missed = 0, failed = 0;
  std::vector<double> plant;  ///< [s] per tick, the plant's advance
};

LoopFigures loopFigures(const Scenario& s, const ClosedLoopRun& run) {
  LoopFigures f;
  int warm_iterations = 0, warm_ticks = 0;
  for (const TickRecord& t : run.ticks) {
    if (t.held && t.iterations == 0) continue;  // the last interval, not solved
    f.solve.push_back(t.solve_seconds);
    f.setup.push_back(t.setup_seconds);
    if (t.warm) warm_iterations += t.iterations, ++warm_ticks;
    f.worst = std::max(f.worst, (t.state.com - t.planned_com).norm());
  }
  f.mean_warm_iterations = warm_ticks ? static_cast<double>(warm_iterations) / warm_ticks : 0.0;
  const Eigen::Vector2d goal = s.task.goal;
  f.final_error = (run.final_state.com.head<2>() - goal).norm();
  f.open_error = (run.open_loop.back().com.head<2>() - goal).norm();
  for (std::size_t k = 0; k < run.ticks.size() && k < run.open_loop.size(); ++k)
    f.open_drift = std::max(f.open_drift, (run.open_loop[k].com - run.ticks[k].planned_com).norm());
  double busy = 0.0;
  for (std::size_t k = 0; k < f.solve.size(); ++k) busy += f.solve[k] + f.setup[k];
  f.achieved_rate = busy > 0.0 ? static_cast<double>(f.solve.size()) / busy : 0.0;
  f.missed = run.missedDeadlines(), f.failed = run.failedSolves();
  f.plant = run.plant_seconds;
  return f;
}

/// mpc.json (docs/outputs.md).
nlohmann::ordered_json summaryJson(const Scenario& s, const std::string& solver, const std::string& plant,
                                   double horizon, double rate, const ClosedLoopRun& run, const LoopFigures& f) {
  nlohmann::ordered_json summary;
  summary["scenario"] = s.name;
  summary["solver"] = solver;
  summary["plant"] = plant;
  summary["horizon"] = horizon;
  summary["rate"] = rate;
  summary["tick_seconds"] = run.tick_seconds;
  summary["ticks"] = run.ticks.size();
  summary["first_plan"] = {{"status", statusName(run.first_plan.status)},
                           {"iterations", run.first_plan.iterations},
                           {"seconds", run.first_plan.seconds}};
  summary["solve_seconds"] = {{"median", quantile(f.solve, 0.5)}, {"p99", quantile(f.solve, 0.99)},
                              {"max", quantile(f.solve, 1.0)}};
  summary["setup_seconds"] = {{"median", quantile(f.setup, 0.5)}, {"p99", quantile(f.setup, 0.99)}};
  summary["assembled_windows"] = run.assembledWindows();
  summary["prepared_shapes"] = {{"count", run.prepared_shapes}, {"seconds", run.prepare_seconds}};
  summary["achieved_rate"] = f.achieved_rate;
  summary["mean_warm_iterations"] = f.mean_warm_iterations;
  summary["missed_deadlines"] = f.missed;
  summary["failed_solves"] = f.failed;
  summary["elastic_start"] = {{"windows", run.elasticStarts()}, {"largest_slack", run.largestStartSlack()}};
  summary["final_position_error"] = f.final_error;
  summary["max_tracking_error"] = f.worst;
  summary["plant_seconds"] = {{"median", quantile(f.plant, 0.5)}, {"p99", quantile(f.plant, 0.99)},
                              {"max", quantile(f.plant, 1.0)}, {"open_loop", run.open_loop_seconds}};
  summary["fell"] = !run.fall.empty();
  if (!run.fall.empty()) summary["fall_time"] = run.fall_time, summary["fall_reason"] = run.fall;
  summary["open_loop"] = {{"final_position_error", f.open_error}, {"max_drift", f.open_drift},
                          {"fell", !run.open_loop_fall.empty()}};
  if (!run.open_loop_fall.empty())
    summary["open_loop"]["fall_time"] = run.open_loop_fall_time, summary["open_loop"]["fall_reason"] = run.open_loop_fall;
  summary["met_rate"] = f.missed == 0 && f.failed == 0;
  return summary;
}

void printFigures(const ClosedLoopRun& run, const LoopFigures& f) {
  std::printf("\nsolve median %.2f ms, p99 %.2f ms; setup median %.2f ms, p99 %.2f ms (%d window shapes assembled "
              "before the loop in %.2f s, %d in it); %d missed deadlines, %d failed solves\n",
              1e3 * quantile(f.solve, 0.5), 1e3 * quantile(f.solve, 0.99), 1e3 * quantile(f.setup, 0.5),
              1e3 * quantile(f.setup, 0.99), run.prepared_shapes, run.prepare_seconds, run.assembledWindows(),
              f.missed, f.failed);
  std::printf("final position error: closed loop %.3f m, open-loop replay %.3f m (largest drift %.3f m)\n",
              f.final_error, f.open_error, f.open_drift);
  std::printf("plant per tick median %.2f ms, p99 %.2f ms, max %.2f ms; open-loop replay %.2f s\n",
              1e3 * quantile(f.plant, 0.5), 1e3 * quantile(f.plant, 0.99), 1e3 * quantile(f.plant, 1.0),
              run.open_loop_seconds);
  if (!run.fall.empty()) std::printf("the closed loop fell at t = %.3f s: %s\n", run.fall_time, run.fall.c_str());
  if (!run.open_loop_fall.empty())
    std::printf("the open-loop replay fell at t = %.3f s: %s\n", run.open_loop_fall_time, run.open_loop_fall.c_str());
  if (run.first_problem) std::printf("%s", swingCheckLine(*run.first_problem, run.worstSwings()).c_str());
}

/// True, with a line on stderr, when the scenario asks for what the closed loop does not do.
bool refusesClosedLoop(const Scenario& s) {
  if (s.planner.enabled) {
    std::cerr << "kleg: mpc: " << s.file << ": planner.enabled: the closed loop replans without the terrain pass\n";
    return true;
  }
  if (s.gait.optimizesDurations()) {
    std::cerr << "kleg: mpc: " << s.file << ": gait.optimize_durations: the closed loop replans windows of the "
              << "written durations\n";
    return true;
  }
  return false;
}

}  // namespace

int runMpc(const MpcArguments& arguments) {
#ifndef KLEG_WITH_SIMULATE
  if (arguments.plant == "mujoco") {
    std::cerr << "kleg: mpc: --plant mujoco: this kleg was built without MuJoCo: run tools/install-deps.sh "
                 "(it installs MuJoCo into .venv) and build again with KLEG_WITH_MUJOCO\n";
    return kBadInput;
  }
#endif
  ScenarioArguments scenario_arguments = arguments.scenario;
  if (!arguments.solver.empty()) scenario_arguments.overrides.push_back("solver.name=" + arguments.solver);
  checkOutputFolderFor(arguments.out, scenario_arguments);
  const std::shared_ptr<const Scenario> scenario = loadScenario(scenario_arguments, arguments.out);
  const Scenario& s = *scenario;
  const double dt = s.gait.dt;
  if (refusesClosedLoop(s)) return kBadInput;
  const std::optional<double> horizon = arguments.horizon ? optionNumber(*arguments.horizon) : horizonOf(s, {});
  if (!horizon) return refuse("--horizon", arguments.horizon.value_or(""), "must be a number of seconds");
  if (const std::string fault = horizonFault(s, *horizon); !fault.empty())
    return refuse("--horizon", arguments.horizon.value_or(""), fault);
  const std::optional<double> rate = arguments.rate ? optionNumber(*arguments.rate) : 1.0 / dt;
  if (!rate) return refuse("--rate", arguments.rate.value_or(""), "must be a number of ticks per second");
  if (const std::string fault = rateFault(s, *rate); !fault.empty())
    return refuse("--rate", arguments.rate.value_or(""), fault);
  const int tick_intervals = tickIntervalsOf(s, *rate);
  SolverOptions options = s.solver;
  options.verbose = false;
  ClosedLoopSettings settings;
  settings.replan.horizon = *horizon;
  settings.tick_intervals = tick_intervals;
  const bool mujoco = arguments.plant == "mujoco";
#ifdef KLEG_WITH_SIMULATE
  std::shared_ptr<simulate::SimulatedPlant> simulated, replayed;  // the closed loop's and the open loop's
  if (mujoco) {
    if (const std::string fault = simulate::simulateModule().mpc_plant_fault(s); !fault.empty()) {
      std::cerr << "kleg: mpc: " << s.file << ": " << fault << " (--plant mujoco)\n";
      return kBadInput;
    }
    settings.plant = [&](PlantRole role) -> std::shared_ptr<RobotPlant> {
      auto plant = simulate::simulateModule().make_mujoco_plant(scenario, simulate::SimulateOptions());
      (role == PlantRole::kClosedLoop ? simulated : replayed) = plant;
      return plant;
    };
  }
#endif
  std::printf("kleg mpc %s: %d legs, %d intervals, window %.3g s, %.4g Hz, solver %s, plant %s\n", s.name.c_str(),
              s.robot.legCount(), s.gait.intervalCount(), *horizon, *rate, options.name.c_str(),
              mujoco ? "MuJoCo (whole-body QP at 1000 Hz)" : "centroidal RK4");
  std::fflush(stdout);
  const int every = std::max(1, static_cast<int>(std::lround(0.25 / (tick_intervals * dt))));
  keepFreedMemoryMapped();
  const ClosedLoopRun run = runClosedLoop(scenario, options, settings, [&](const TickRecord& t, int count) {
    const int k = static_cast<int>(std::lround(t.time / (tick_intervals * dt)));
    if (arguments.quiet || (k % every != 0 && k + 1 != count)) return;
    std::printf("  t %6.2f s  tick %4d/%d  setup %5.2f ms  solve %6.2f ms  %2d it  %-10s |c - c_plan| %.3f m\n",
                t.time, k + 1, count, 1e3 * t.setup_seconds, 1e3 * t.solve_seconds, t.iterations,
                statusName(t.status), (t.state.com - t.planned_com).norm());
    std::fflush(stdout);
  });
  if (!run.first_plan.usable()) {
    std::printf("the first plan failed: %s\n", run.first_plan.brief().c_str());
    return kNotConverged;
  }

  const LoopFigures figures = loopFigures(s, run);
  OutputFolder folder(arguments.out);
  folder.write("mpc.csv", csvText(s, run));
  folder.write("mpc.json", summaryJson(s, options.name, arguments.plant, *horizon, *rate, run, figures).dump(2) + "\n");
#ifdef KLEG_WITH_SIMULATE
  std::string simulated_text;
  if (simulated) {
    const simulate::SimulationRun simulation = simulated->finish();
    // The reports' legs and joints are the first plan's; their horizon the whole plan's.
    simulate::SimulationPlan reported = simulated->firstPlan();
    reported.time = {s.task.start_time, s.gait.intervalCount() * dt};
    const simulate::SimulateModule& simulator = simulate::simulateModule();
    folder.write("simulate.csv", simulator.simulation_csv(reported, simulation));
    folder.write("simulate.json", simulator.simulation_json(reported, simulation, simulated->options()));
    simulated_text = simulator.simulation_summary_text(reported, simulation);
    char line[160];
    std::snprintf(line, sizeof line, "joint space of the ticks' plans %.2f s (closed loop), %.2f s (open loop)\n",
                  simulated->passSeconds(), replayed ? replayed->passSeconds() : 0.0);
    simulated_text += line;
  }
#endif
  if (arguments.plots) drawFigures(folder, {"mpc", folder.staging()}, Deadline());
  printFigures(run, figures);
#ifdef KLEG_WITH_SIMULATE
  std::fputs(simulated_text.c_str(), stdout);
#endif
  for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  return figures.missed == 0 && figures.failed == 0 && run.fall.empty() ? kConverged : kNotConverged;
}

Command addMpcCommand(CLI::App& kleg) {
  auto mpc = std::make_shared<MpcArguments>();
  CLI::App* command = kleg.add_subcommand("mpc", "replan in closed loop against a simulated robot, pushes and all");
  addScenarioOptions(command, mpc->scenario);
  command->add_option("--solver", mpc->solver, solverChoice(" or ") + " (default: the scenario's)")
      ->type_name("NAME");
  // Kept as written, for the refusal to quote, and unset when left out.
  command
      ->add_option_function<std::string>(
          "--horizon", [mpc](const std::string& text) { mpc->horizon = text; },
          "the receding window [s], one interval to the plan's length (default: 0.6, or the plan if shorter)")
      ->type_name("H");
  command
      ->add_option_function<std::string>(
          "--rate", [mpc](const std::string& text) { mpc->rate = text; },
          "ticks per second; 1/rate a whole number of gait.dt, at most the plan (default: 1/dt)")
      ->type_name("HZ");
  command->add_option("--out", mpc->out, "output folder (default: " + mpc->out + ")")->type_name("DIR");
  command->add_option("--plant", mpc->plant, "rk4: the centroidal model; mujoco: the URDF robot in MuJoCo, tracked by the whole-body QP")
      ->type_name("NAME")
      ->check(CLI::Validator(
          [](std::string& name) {
            return name == "rk4" || name == "mujoco" ? std::string() : name + " is not a plant: must be rk4 or mujoco";
          },
          ""))
      ->default_val("rk4");
  command->add_flag("--quiet", mpc->quiet, "no per-tick progress");
  command->add_flag_callback("--no-plots", [mpc] { mpc->plots = false; }, "skip the figures");
  return {command, [mpc] { return runMpc(*mpc); }};
}

}  // namespace kleg::cli
