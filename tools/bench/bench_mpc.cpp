/// The closed loop of examples/quadruped_mpc.yaml (a 2 m trot shoved
/// sideways by 150 N) replanned every 0.02 s over a 0.6 s window (30
/// intervals), per solver and per start of each window: from the previous
/// solution shifted with its multipliers, with x only (the baseline), and
/// cold from the plain guess, the loop run R times. Per row, over the ticks
/// of every run: median and p99 per-tick solve time, median setup (the
/// window's data, its problem updated or assembled, the shifted start),
/// median and p99 CPU time of a tick's setup and solve (the targets: 0.5 ms
/// and 1 ms), mean and largest iterations, the rate the solves would hold,
/// the ticks over the 0.02 s deadline, the ticks that did not converge
/// (infeasible, or at the iteration cap) and of those the ticks marked at
/// the cap (their last iterate applied), the windows whose held feet's
/// reach rows took slack (elastic_start.h), and the final position error of the
/// last run. Every window shape is assembled and analysed before each
/// loop (the time it takes is printed, not counted in the ticks).
///
///   kleg_bench_mpc [SCENARIO] [--solver a,b] [--repeats R] [--set model=rigid_body] [--warm-barrier MU]
///                  [--max-iterations N] [--tolerance TOL] [--elastic 0|1]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/replan/closed_loop.h"
#include "kleg/replan/freed_memory.h"
#include "bench_command_line.h"
#include "bench_statistics.h"

namespace {

using namespace kleg;

constexpr double kMedianTarget = 0.5e-3;  ///< [s] CPU time of a tick's setup and solve
constexpr double kTailTarget = 1e-3;      ///< [s] its 99th percentile

constexpr const char* kAbout =
    "The closed loop of a receding-horizon scenario per solver: warm with "
    "multipliers, warm with x only, and cold.";

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

struct Mode {
  const char* name;
  bool warm, multipliers;
};

void row(const std::shared_ptr<const Scenario>& scenario, const std::string& solver, const Mode& mode,
         double warm_barrier, int max_iterations, double tolerance, bool elastic_start, int repeats) {
  SolverOptions options = scenario->solver;
  options.name = solver;
  options.verbose = false;
  ClosedLoopSettings settings;
  settings.replan.horizon = 0.6;
  settings.replan.warm_start = mode.warm;
  settings.replan.warm_multipliers = mode.multipliers;
  if (warm_barrier > 0.0) settings.replan.warm_barrier = warm_barrier;
  settings.replan.max_iterations = max_iterations;
  settings.replan.tolerance = tolerance;
  settings.replan.elastic_start = elastic_start;
  settings.tick_intervals = 1;
  std::vector<double> solve, setup, cpu;
  double iterations = 0.0, busy = 0.0, error = 0.0, prepare = 0.0;
  int missed = 0, failed = 0, capped = 0, elastic = 0, most_iterations = 0, shapes = 0;
  std::size_t ticks = 0;
  keepFreedMemoryMapped();  // as kleg mpc does
  for (int r = 0; r < repeats; ++r) {
    const ClosedLoopRun run = runClosedLoop(scenario, options, settings);
    if (!run.first_plan.usable()) {
      std::printf("| %-9s | %-11s | the first plan failed: %s\n", solver.c_str(), mode.name,
                  run.first_plan.brief().c_str());
      return;
    }
    for (const TickRecord& t : run.ticks) {
      if (t.held && t.iterations == 0) continue;  // the last interval runs on the plan before it
      solve.push_back(t.solve_seconds);
      setup.push_back(t.setup_seconds);
      cpu.push_back(t.cpu_seconds);
      iterations += t.iterations;
      most_iterations = std::max(most_iterations, t.iterations);
      busy += t.solve_seconds + t.setup_seconds;
      if (t.status == SolverStatus::kMaxIterations && !t.held) ++capped;
    }
    elastic += run.elasticStarts();
    missed += run.missedDeadlines();
    failed += run.failedSolves();
    ticks += run.ticks.size();
    prepare += run.prepare_seconds / repeats;
    shapes = run.prepared_shapes;
    error = (run.final_state.com.head<2>() - scenario->task.goal).norm();
  }
  std::printf("| %-9s | %-11s | %8.2f | %8.2f | %8.3f | %7.3f | %7.3f | %5.2f | %4d | %7.0f | %4d/%-4zu | %5d | %6d | "
              "%7d | %7.4f | %3d, %5.3f |\n",
              solver.c_str(), mode.name, 1e3 * quantile(solve, 0.5), 1e3 * quantile(solve, 0.99),
              1e3 * quantile(setup, 0.5), 1e3 * quantile(cpu, 0.5), 1e3 * quantile(cpu, 0.99),
              solve.empty() ? 0.0 : iterations / static_cast<double>(solve.size()), most_iterations,
              busy > 0.0 ? static_cast<double>(solve.size()) / busy : 0.0, missed, ticks, failed, capped, elastic, error, shapes,
              prepare);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_mpc.yaml";
  std::vector<std::string> solvers = {"kleg-ipm", "ipopt"};
  std::vector<std::string> overrides;
  double warm_barrier = 0.0;  // 0: ReplanSettings' own
  int repeats = 6;            // 6 × 180 ticks of quadruped_mpc
  int max_iterations = 0;     // 0: the solver's own
  double tolerance = 0.0;     // 0: the solver's own
  int elastic = 1;            // the loop's own: the first interval's fixed rows softened
  kleg::bench::CommandLine command_line("kleg_bench_mpc", kAbout);
  command_line.scenario(file).solvers(solvers).repeats(repeats).overrides(overrides).option(
      "--warm-barrier", warm_barrier, "the barrier a warm start begins at (0: the loop's own)").option(
      "--max-iterations", max_iterations, "the most iterations a tick's solve may take (0: the solver's own)").option(
      "--tolerance", tolerance, "the tolerance of a tick's solve (0: the solver's own)").option(
      "--elastic", elastic, "1: the held feet's reach rows take an L1 slack (the loop's own), 0: they stay hard");
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  std::shared_ptr<const Scenario> scenario;
  try {
    scenario = std::make_shared<const Scenario>(loadScenarioFile(file, overrides));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("%s (model %s): window 0.6 s (%d intervals of %.3g s), a tick per interval, deadline %.3g s, "
              "%d runs of the loop per row, at most %d iterations a tick to a tolerance of %.3g; CPU targets: median "
              "%.3g ms, p99 %.3g ms\n\n",
              file.c_str(), modelName(scenario->model), static_cast<int>(std::lround(0.6 / scenario->gait.dt)),
              scenario->gait.dt, scenario->gait.dt, repeats,
              max_iterations > 0 ? max_iterations : scenario->solver.max_iterations,
              tolerance > 0.0 ? tolerance : scenario->solver.tolerance, 1e3 * kMedianTarget, 1e3 * kTailTarget);
  std::printf("| solver    | start       | median ms | p99 ms | setup ms | CPU ms | CPU p99 | iter. | most | rate Hz | missed    | "
              "fails | capped | elastic | final m | shapes, prepared in s |\n");
  std::printf("|-----------|-------------|----------:|-------:|---------:|-------:|--------:|------:|-----:|--------:|----------:|"
              "------:|-------:|--------:|--------:|------:|\n");
  const Mode modes[] = {{"multipliers", true, true}, {"x only", true, false}, {"cold", false, false}};
  for (const std::string& solver : solvers)
    for (const Mode& mode : modes)
      row(scenario, solver, mode, warm_barrier, max_iterations, tolerance, elastic != 0, repeats);
  return 0;
}
