/// Benchmark of optimized swing feet against drawn ones, side by side:
///   kleg_bench_swing [SCENARIO.yaml] [--repeats R] [--solver NAME] [--dt a,b,c] [--set key=value …]
/// For each Δt the scenario is assembled and solved with robot.swing: drawn
/// and with robot.swing: optimized (kleg-ipm unless told otherwise). It
/// prints per grid and mode the medians over R repeats of the setup (the
/// assembly, terrain pass and swing terrains included, CPU seconds), the
/// iterations, the first solve of the problem (its patterns analysed anew),
/// the repeated solve on the wall clock and in CPU time, the CPU time per
/// iteration, and the ratio of the optimized solve to the drawn one (CPU
/// and wall clock); then per mode the exponent p of a least-squares fit
/// solve ∝ knots^p over the grids. Every repeat takes every grid and mode in
/// turn, so that a change of load hits all of them alike. Last, per grid,
/// the iterations of the optimized problem from its own guess, from that
/// guess with P replaced by the optimum's, and from there with the
/// optimum's multipliers too (where the solver takes them): how much of the
/// iterations a better guess of P could save.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "bench_command_line.h"
#include "bench_statistics.h"

namespace {

constexpr const char* kAbout = "The trot with optimized swing feet beside its drawn ones, over the grid.";

using kleg::bench::logLogSlope;
using kleg::bench::median;
using kleg::bench::processSeconds;

constexpr const char* kModes[2] = {"drawn", "optimized"};

/// One scenario under one robot.swing, and what its repeats measured.
struct Case {
  std::shared_ptr<const kleg::Scenario> scenario;
  kleg::PlanningProblem pp;
  kleg::SolverOptions options;
  std::vector<double> setup, first, seconds, cpu, iterations;
  kleg::SolverResult last;  ///< the last repeat's solve
};

/// The problem's initial guess with every P_λ,j taken from `x`.
Eigen::VectorXd guessWithSwingsOf(const kleg::PlanningProblem& pp, const Eigen::VectorXd& x) {
  Eigen::VectorXd guess = pp.problem.initialGuess();
  const kleg::Layout& L = pp.layout;
  for (int i = 0; i < L.knot_count; ++i)
    for (int leg = 0; leg < L.leg_count; ++leg)
      if (const int p = L.swingIndex(i, leg); p >= 0) guess.segment<3>(p) = x.segment<3>(p);
  return guess;
}

struct Grid {
  std::string dt;
  std::vector<Case> cases;  ///< drawn, optimized
};

Case makeCase(const std::string& path, std::vector<std::string> sets) {
  auto scenario = std::make_shared<const kleg::Scenario>(kleg::loadScenarioFile(path, sets));
  Case c{scenario, kleg::assemble(scenario), scenario->solver, {}, {}, {}, {}, {}, {}};
  c.options.verbose = false;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::string solver_name = "kleg-ipm";
  std::vector<std::string> steps{"0.02", "0.01", "0.005", "0.0025"};
  std::vector<std::string> overrides;
  int repeats = 7;
  kleg::bench::CommandLine command_line("kleg_bench_swing", kAbout);
  command_line.scenario(scenario_path).repeats(repeats).solver(solver_name).steps(steps).overrides(overrides);
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  const std::unique_ptr<kleg::Solver> solver = kleg::makeSolver(solver_name);
  if (!solver) {
    std::fprintf(stderr, "--solver %s: unknown solver\n", solver_name.c_str());
    return 2;
  }

  std::vector<Grid> grids;
  for (const std::string& dt : steps) {
    try {
      Grid grid{dt, {}};
      for (const char* mode : kModes) {
        std::vector<std::string> sets = overrides;
        sets.push_back("gait.dt=" + dt);
        sets.push_back(std::string("robot.swing=") + mode);
        grid.cases.push_back(makeCase(scenario_path, sets));
      }
      grids.push_back(std::move(grid));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dt %s: %s\n", dt.c_str(), e.what());
      return 2;
    }
  }
  std::string set_text;
  for (const std::string& o : overrides) set_text += " --set " + o;
  std::printf("kleg_bench_swing %s%s, solver %s, medians of %d repeats\n", scenario_path.c_str(), set_text.c_str(),
              solver_name.c_str(), repeats);

  for (int r = 0; r < repeats; ++r)
    for (Grid& grid : grids)
      for (Case& c : grid.cases) {
        const double setup_start = processSeconds();
        kleg::assemble(c.scenario);
        c.setup.push_back(processSeconds() - setup_start);
        // The first solve follows another problem's, so it analyses the
        // patterns anew; the timed one repeats it.
        c.first.push_back(solver->solve(c.pp.problem, c.options).seconds);
        const double cpu_start = processSeconds();
        const kleg::SolverResult result = solver->solve(c.pp.problem, c.options);
        c.cpu.push_back(processSeconds() - cpu_start);
        c.seconds.push_back(result.seconds);
        c.iterations.push_back(result.iterations);
        c.last = result;
      }

  std::printf("%8s %6s %10s %7s %7s %5s %9s %9s %9s %9s %9s %7s %7s %15s %10s\n", "dt", "knots", "swing", "vars",
              "cons", "iter", "setup[s]", "first[s]", "solve[s]", "cpu[s]", "iter[ms]", "×cpu", "×solve", "objective",
              "status");
  std::vector<double> knots;
  std::vector<double> solve_medians[2], cpu_medians[2];
  for (const Grid& grid : grids) {
    knots.push_back(grid.cases[0].pp.layout.knot_count);
    const double drawn_cpu = median(grid.cases[0].cpu), drawn_solve = median(grid.cases[0].seconds);
    for (int m = 0; m < 2; ++m) {
      const Case& c = grid.cases[static_cast<std::size_t>(m)];
      const double solve = median(c.seconds), cpu = median(c.cpu), iterations = median(c.iterations);
      solve_medians[m].push_back(solve);
      cpu_medians[m].push_back(cpu);
      std::printf("%8s %6d %10s %7d %7d %5.0f %9.4f %9.4f %9.4f %9.4f %9.3f %7.2f %7.2f %15.10g %10s\n",
                  grid.dt.c_str(), c.pp.layout.knot_count, kModes[m], c.pp.problem.variableCount(),
                  c.pp.problem.constraintCount(), iterations, median(c.setup), median(c.first), solve, cpu,
                  1e3 * cpu / std::max(iterations, 1.0), cpu / std::max(drawn_cpu, 1e-12),
                  solve / std::max(drawn_solve, 1e-12), c.last.objective, kleg::statusName(c.last.status));
    }
  }
  if (knots.size() >= 2 && knots.front() != knots.back())
    for (int m = 0; m < 2; ++m)
      std::printf("%s: solve time grows as knots^%.2f, CPU time as knots^%.2f (least-squares fits over %zu grids; "
                  "1 is linear)\n",
                  kModes[m], logLogSlope(knots, solve_medians[m]), logLogSlope(knots, cpu_medians[m]), knots.size());
  std::printf("optimized, iterations from: %8s %6s %9s %14s\n", "dt", "guess", "optimum P", "P, multipliers");
  for (const Grid& grid : grids) {
    const Case& c = grid.cases[1];
    if (!c.last.usable()) continue;
    kleg::StartPoint start;
    start.x = guessWithSwingsOf(c.pp, c.last.x);
    const int from_p = solver->solveFrom(c.pp.problem, c.options, start).iterations;
    std::string with_multipliers = "-";
    if (solver->takesMultipliers() && c.last.row_multipliers.size() > 0) {
      start.row_multipliers = c.last.row_multipliers;
      start.lower_multipliers = c.last.lower_multipliers;
      start.upper_multipliers = c.last.upper_multipliers;
      with_multipliers = std::to_string(solver->solveFrom(c.pp.problem, c.options, start).iterations);
    }
    std::printf("%27s %8s %6.0f %9d %14s\n", "", grid.dt.c_str(), median(c.iterations), from_p,
                with_multipliers.c_str());
  }
  return 0;
}
