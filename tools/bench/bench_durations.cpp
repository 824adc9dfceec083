/// Benchmark of optimized phase durations against the written ones, side by side:
///   kleg_bench_durations [SCENARIO.yaml] [--repeats R] [--solver A,B,…] [--set key=value …]
/// The scenario as written (fixed durations) and with gait.optimize_durations
/// ({} unless the scenario sets it) are solved in turn by each solver (by
/// default ipopt and kleg-ipm, those of them built), R times each; it prints
/// the medians of iterations and solve seconds, the objectives, and the
/// ratio of the optimized solve time to the fixed one.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "bench_solvers.h"
#include "bench_command_line.h"
#include "bench_statistics.h"


namespace {

constexpr const char* kAbout = "The trot with optimized phase durations beside its written durations, per solver.";

using kleg::bench::median;

struct Figures {
  std::vector<double> iterations, seconds;
  double objective = 0.0;
  std::string status;
};

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::vector<std::string> solver_names = kleg::bench::defaultSolvers();
  std::vector<std::string> overrides;
  int repeats = 5;
  kleg::bench::CommandLine command_line("kleg_bench_durations", kAbout);
  command_line.scenario(scenario_path).repeats(repeats).solvers(solver_names).overrides(overrides);
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  try {
    // The two problems: the written durations, and the same gait with them free.
    auto timed = std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(scenario_path, overrides));
    if (!timed->gait.optimizesDurations()) {
      std::vector<std::string> sets = overrides;
      sets.push_back("gait.optimize_durations={}");
      timed = std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(scenario_path, sets));
    }
    auto fixed = std::make_shared<kleg::Scenario>(*timed);
    fixed->gait.duration_bounds.clear();
    const kleg::PlanningProblem problems[2] = {kleg::assemble(fixed), kleg::assemble(timed)};
    const char* const kinds[2] = {"fixed", "optimized"};

    std::string set_text;
    for (const std::string& o : overrides) set_text += " --set " + o;
    std::printf("kleg_bench_durations %s%s, medians of %d solves; %d knots, %zu phases\n", scenario_path.c_str(),
                set_text.c_str(), repeats, problems[0].layout.knot_count, timed->gait.phases.size());
    std::printf("%10s %10s %7s %6s %10s %14s %8s %10s\n", "solver", "durations", "vars", "iter", "solve[s]",
                "objective", "time×", "status");
    for (const std::string& name : solver_names) {
      const std::unique_ptr<kleg::Solver> solver = kleg::makeSolver(name);
      if (!solver) {
        std::fprintf(stderr, "unknown solver %s\n", name.c_str());
        return 2;
      }
      Figures figures[2];
      // The two problems take turns, so a change of load hits both.
      for (int r = 0; r < repeats; ++r)
        for (int k = 0; k < 2; ++k) {
          kleg::SolverOptions options = problems[k].scenario->solver;
          options.verbose = false;
          const kleg::SolverResult result = solver->solve(problems[k].problem, options);
          figures[k].iterations.push_back(result.iterations);
          figures[k].seconds.push_back(result.seconds);
          figures[k].objective = result.objective;
          figures[k].status = kleg::statusName(result.status);
        }
      const double base = median(figures[0].seconds);
      for (int k = 0; k < 2; ++k)
        std::printf("%10s %10s %7d %6.0f %10.4f %14.8g %8.2f %10s\n", name.c_str(), kinds[k],
                    problems[k].problem.variableCount(), median(figures[k].iterations), median(figures[k].seconds),
                    figures[k].objective, median(figures[k].seconds) / std::max(base, 1e-12),
                    figures[k].status.c_str());
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", scenario_path.c_str(), e.what());
    return 2;
  }
  return 0;
}
