/// Benchmark of the solvers as the grid is refined, side by side in one run:
///   kleg_bench [SCENARIO.yaml] [--repeats R] [--solver A,B,…] [--dt a,b,c] [--set key=value …]
/// For each Δt and each solver (by default ipopt and kleg-ipm, those of them
/// built) it prints the problem size and the medians over R solves of
/// iterations, solve seconds, seconds per iteration, the share of the solve
/// spent in kleg's own function evaluations, and seconds per knot (about
/// constant if the solve grows linearly with the number of knots), then per
/// solver the exponent p of a least-squares fit solve ∝ knots^p over the grid.
/// The grids and the solvers take turns on every repeat, so a change of load
/// hits all of them alike; with several grids each timed solve follows an
/// untimed one of the same problem, so that it is a repeated solve.
/// Beside the wall-clock solve it prints the process CPU time of the solve:
/// on a machine shared with other work the wall clock also counts the time
/// the bench waits for a core, the CPU time does not, so the exponent is
/// fitted on both (and per iteration, since the iteration count may change
/// with the grid).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/phases/scenario_loader.h"
#include "bench_solvers.h"
#include "bench_command_line.h"
#include "bench_statistics.h"


namespace {

constexpr const char* kAbout = "The solvers side by side as the grid is refined: medians and the growth exponent.";

using kleg::bench::median;
using kleg::bench::logLogSlope;
using kleg::bench::processSeconds;

/// The single-core rate of a large dense matrix product in this build
/// (Eigen, the same flags as the solvers) [GFLOP/s]: the best of a few.
double denseProductRate() {
  constexpr int kSize = 384;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(kSize, kSize), b = Eigen::MatrixXd::Random(kSize, kSize);
  Eigen::MatrixXd c(kSize, kSize);
  double best = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const double start = processSeconds();
    c.noalias() = a * b;
    const double seconds = processSeconds() - start;
    if (seconds > 0.0) best = std::max(best, 2.0 * kSize * kSize * kSize / seconds * 1e-9);
  }
  return best + 0.0 * c(0, 0);
}

/// Per grid and solver that counts its linear algebra (kleg-ipm): the
/// factorizations and solves per iteration, their floating-point operations,
/// the CPU time per knot and iteration, and the rate the whole solve
/// achieves, beside the dense product's.
template <typename Grids>
void printLinearAlgebra(const Grids& grids, const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& per_iteration) {
  bool any = false;
  for (const auto& grid : grids)
    for (const kleg::LinearAlgebraCount& count : grid.linear_algebra) any = any || count.flops() > 0.0;
  if (!any) return;
  std::printf("\nlinear algebra per iteration (counted from the fronts' sizes; a multiply-add is 2 flops):\n");
  std::printf("%8s %6s %10s %7s %7s %11s %11s %13s %9s\n", "dt", "knots", "solver", "fact.", "solves",
              "fact[Mflop]", "solve[Mflop]", "cpu/knot[us]", "GFLOP/s");
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const auto& grid = grids[g];
    const int knots = grid.pp.layout.knot_count;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const kleg::LinearAlgebraCount& count = grid.linear_algebra[k];
      const double iterations = std::max(1.0, median(grid.iterations[k]));
      if (count.flops() <= 0.0) continue;
      const double cpu = per_iteration[k][g];
      std::printf("%8s %6d %10s %7.2f %7.2f %11.3f %11.3f %13.2f %9.2f\n", grid.dt.c_str(), knots, names[k].c_str(),
                  count.factorizations / iterations, count.solves / iterations, 1e-6 * count.factor_flops / iterations,
                  1e-6 * count.solve_flops / iterations, 1e6 * cpu / knots, 1e-9 * count.flops() / iterations / cpu);
    }
  }
  std::printf("a dense %dx%d matrix product on one core: %.2f GFLOP/s (the best of 5)\n", 384, 384,
              denseProductRate());
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::vector<std::string> solver_names = kleg::bench::defaultSolvers();
  std::vector<std::string> steps{"0.02", "0.01", "0.005", "0.0025"};
  std::vector<std::string> overrides;
  int repeats = 11;
  kleg::bench::CommandLine command_line("kleg_bench", kAbout);
  command_line.scenario(scenario_path).repeats(repeats).solvers(solver_names).steps(steps).overrides(overrides);
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  std::vector<std::unique_ptr<kleg::Solver>> solvers;
  std::string listed;
  for (const std::string& name : solver_names) {
    solvers.push_back(kleg::makeSolver(name));
    if (!solvers.back()) {
      std::fprintf(stderr, "unknown solver %s\n", name.c_str());
      return 2;
    }
    listed += (listed.empty() ? "" : ", ") + name;
  }

  std::string set_text;
  for (const std::string& o : overrides) set_text += " --set " + o;
  std::printf("kleg_bench %s%s, solvers %s, medians of %d solves\n", scenario_path.c_str(), set_text.c_str(),
              listed.c_str(), repeats);
  std::printf("%8s %6s %8s %9s %10s %6s %10s %10s %10s %9s %12s %10s\n", "dt", "knots", "vars", "cons", "solver", "iter",
              "solve[s]", "cpu[s]", "iter[ms]", "eval[%]", "s/knot[us]", "status");
  // Every grid is assembled first; then the grids and the solvers take
  // turns on every repeat, so that a change of load hits all of them alike.
  struct Grid {
    std::string dt;
    kleg::PlanningProblem pp;
    kleg::SolverOptions options;
    std::vector<std::vector<double>> seconds, cpu, iterations, shares;
    std::vector<std::string> status;
    std::vector<kleg::LinearAlgebraCount> linear_algebra;  ///< of the last solve, per solver
  };
  std::vector<Grid> grids;
  for (const std::string& dt : steps) {
    try {
      std::vector<std::string> sets = overrides;
      sets.push_back("gait.dt=" + dt);
      auto scenario = std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(scenario_path, sets));
      Grid grid{dt, kleg::assemble(scenario), scenario->solver, {}, {}, {}, {}, {}};
      grid.options.verbose = false;
      for (auto* samples : {&grid.seconds, &grid.cpu, &grid.iterations, &grid.shares}) samples->resize(solvers.size());
      grid.status.resize(solvers.size());
      grid.linear_algebra.resize(solvers.size());
      grids.push_back(std::move(grid));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dt %s: %s\n", dt.c_str(), e.what());
      return 2;
    }
  }
  for (int r = 0; r < repeats; ++r)
    for (Grid& grid : grids)
      for (std::size_t k = 0; k < solvers.size(); ++k) {
        // With several grids an untimed solve comes first, so that the timed
        // one is a repeated solve of its grid (what a solver keeps from one
        // solve for the next is kept for the last problem only).
        if (grids.size() > 1) solvers[k]->solve(grid.pp.problem, grid.options);
        const double cpu_start = processSeconds();
        const kleg::SolverResult result = solvers[k]->solve(grid.pp.problem, grid.options);
        grid.cpu[k].push_back(processSeconds() - cpu_start);
        grid.seconds[k].push_back(result.seconds);
        grid.iterations[k].push_back(result.iterations);
        grid.shares[k].push_back(100.0 * result.evaluation_seconds / std::max(result.seconds, 1e-12));
        grid.status[k] = kleg::statusName(result.status);
        grid.linear_algebra[k] = result.linear_algebra;
      }

  std::vector<double> knot_counts;
  std::vector<std::vector<double>> solve_medians(solvers.size()), cpu_medians(solvers.size()),
      per_iteration_medians(solvers.size());
  for (const Grid& grid : grids) {
    const int knots = grid.pp.layout.knot_count;
    knot_counts.push_back(knots);
    for (std::size_t k = 0; k < solvers.size(); ++k) {
      const double solve = median(grid.seconds[k]), cpu_solve = median(grid.cpu[k]), iters = median(grid.iterations[k]);
      solve_medians[k].push_back(solve);
      cpu_medians[k].push_back(cpu_solve);
      per_iteration_medians[k].push_back(cpu_solve / std::max(iters, 1.0));
      std::printf("%8s %6d %8d %9d %10s %6.0f %10.4f %10.4f %10.3f %9.1f %12.1f %10s\n", grid.dt.c_str(), knots,
                  grid.pp.problem.variableCount(), grid.pp.problem.constraintCount(), solver_names[k].c_str(), iters,
                  solve, cpu_solve, 1e3 * solve / std::max(iters, 1.0), median(grid.shares[k]), 1e6 * solve / knots,
                  grid.status[k].c_str());
    }
  }
  if (knot_counts.size() >= 2 && knot_counts.front() != knot_counts.back())
    for (std::size_t k = 0; k < solvers.size(); ++k)
      std::printf("%s: solve time grows as knots^%.2f, CPU time as knots^%.2f, CPU time per iteration as knots^%.2f "
                  "(least-squares fits over %zu grids; 1 is linear)\n",
                  solver_names[k].c_str(), logLogSlope(knot_counts, solve_medians[k]),
                  logLogSlope(knot_counts, cpu_medians[k]), logLogSlope(knot_counts, per_iteration_medians[k]),
                  knot_counts.size());
  printLinearAlgebra(grids, solver_names, per_iteration_medians);
  return 0;
}
