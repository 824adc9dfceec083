/// Benchmark of the Ipopt solve as the grid is refined:
///   kleg_bench [SCENARIO.yaml] [--repeats R] [--solver NAME] [--dt a,b,c]
/// For each Δt it prints the problem size and the medians over R solves of
/// iterations, solve seconds, the share of the solve spent in kleg's own
/// function evaluations, and seconds per knot (which should stay about
/// constant if the solve grows linearly with the number of knots), then the
/// exponent p of a least-squares fit solve ∝ knots^p over the grid.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/phases/scenario_loader.h"

#ifndef KLEG_EXAMPLES_DIR
#define KLEG_EXAMPLES_DIR "examples"
#endif

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> parts;
  std::stringstream stream(list);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  return parts;
}

/// Slope of the least-squares line through (log x, log y).
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += std::log(x[i]) / n, my += std::log(y[i]) / n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = std::log(x[i]) - mx;
    sxy += dx * (std::log(y[i]) - my);
    sxx += dx * dx;
  }
  return sxy / sxx;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::string solver_name = kleg::SolverOptions{}.name;  // the library's default
  std::vector<std::string> steps{"0.02", "0.01", "0.005", "0.0025"};
  int repeats = 5;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--repeats" && a + 1 < argc) repeats = std::max(1, std::atoi(argv[++a]));
    else if (arg == "--solver" && a + 1 < argc) solver_name = argv[++a];
    else if (arg == "--dt" && a + 1 < argc) steps = split(argv[++a]);
    else scenario_path = arg;
  }

  std::printf("kleg_bench %s, solver %s, medians of %d solves\n", scenario_path.c_str(), solver_name.c_str(), repeats);
  std::printf("%8s %6s %8s %9s %6s %10s %10s %9s %12s %10s\n", "dt", "knots", "vars", "cons", "iter", "solve[s]",
              "setup[s]", "eval[%]", "s/knot[us]", "status");
  std::vector<double> knot_counts, solve_medians;
  for (const std::string& dt : steps) {
    try {
      const auto setup_start = std::chrono::steady_clock::now();
      auto scenario = std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(scenario_path, {"gait.dt=" + dt}));
      const kleg::PlanningProblem pp = kleg::assemble(scenario);
      const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();
      kleg::SolverOptions options = scenario->solver;
      options.verbose = false;
      const auto solver = kleg::makeSolver(solver_name);
      if (!solver) {
        std::fprintf(stderr, "unknown solver %s\n", solver_name.c_str());
        return 2;
      }
      std::vector<double> seconds, iterations, shares;
      std::string status;
      for (int r = 0; r < repeats; ++r) {
        const kleg::SolverResult result = solver->solve(pp.problem, options);
        seconds.push_back(result.seconds);
        iterations.push_back(result.iterations);
        shares.push_back(100.0 * result.evaluation_seconds / std::max(result.seconds, 1e-12));
        status = kleg::statusName(result.status);
      }
      const int knots = pp.layout.knot_count;
      knot_counts.push_back(knots);
      solve_medians.push_back(median(seconds));
      std::printf("%8s %6d %8d %9d %6.0f %10.4f %10.4f %9.1f %12.1f %10s\n", dt.c_str(), knots,
                  pp.problem.variableCount(), pp.problem.constraintCount(), median(iterations), median(seconds), setup,
                  median(shares), 1e6 * median(seconds) / knots, status.c_str());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dt %s: %s\n", dt.c_str(), e.what());
      return 2;
    }
  }
  if (knot_counts.size() >= 2 && knot_counts.front() != knot_counts.back())
    std::printf("solve time grows as knots^%.2f (least-squares fit over %zu grids; 1 is linear)\n",
                logLogSlope(knot_counts, solve_medians), knot_counts.size());
  return 0;
}
