/// Benchmark of the model ladder:
///   kleg_bench_models [--repeats R]
/// prints the medians over R solves, each scenario with its own solver, of
///   (a) the default trot as centroidal and as rigid_body (solve seconds,
///       iterations, and the rigid/centroidal time ratio),
///   (b) the 90° turn on the spot (examples/quadruped_turn.yaml),
///   (c) every example solved cold and warm-started from the point-mass
///       relaxation (solver.warm_start: point_mass): the final model's
///       iterations and seconds side by side, and the relaxation's own.
/// Setup (terrain pass, assembly) is outside every figure.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/error.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/phases/gait_builder.h"
#include "kleg/phases/scenario_loader.h"
#include "kleg/solvers/solver_registry.h"
#include "bench_command_line.h"
#include "bench_statistics.h"

#ifndef KLEG_JUMP_PLUGIN
#define KLEG_JUMP_PLUGIN ""
#endif

namespace {

constexpr const char* kAbout =
    "The model ladder: centroidal against rigid_body, the turn, and every example "
    "with and without the point-mass warm start.";

using kleg::bench::median;

using kleg::PlanningProblem;
using kleg::SolverResult;

struct Figures {
  double iterations = 0.0;  ///< median
  double seconds = 0.0;     ///< median solve [s]
  bool converged = true;    ///< every solve
};

SolverResult solveOnce(const PlanningProblem& pp) {
  kleg::SolverOptions options = pp.scenario->solver;
  options.verbose = false;
  return kleg::makeSolver(options.name)->solve(pp.problem, options);
}

Figures solveRepeatedly(const PlanningProblem& pp, int repeats) {
  std::vector<double> iterations, seconds;
  Figures f;
  for (int r = 0; r < repeats; ++r) {
    const SolverResult result = solveOnce(pp);
    iterations.push_back(result.iterations);
    seconds.push_back(result.seconds);
    f.converged = f.converged && result.converged();
  }
  f.iterations = median(iterations);
  f.seconds = median(seconds);
  return f;
}

/// The point-mass solve, then the warm-started solve of the scenario's model, R times.
struct WarmFigures {
  Figures relaxed, final;
  double total = 0.0;  ///< median of relaxed + final seconds
};

WarmFigures warmRepeatedly(std::vector<PlanningProblem>& both, int repeats) {
  std::vector<double> relaxed_iterations, relaxed_seconds, iterations, seconds, total;
  WarmFigures w;
  for (int r = 0; r < repeats; ++r) {
    const SolverResult relaxed = solveOnce(both[0]);
    both[1].problem.setInitialGuess(kleg::warmStartGuess(both[0], relaxed.x, both[1]));
    const SolverResult result = solveOnce(both[1]);
    relaxed_iterations.push_back(relaxed.iterations);
    relaxed_seconds.push_back(relaxed.seconds);
    iterations.push_back(result.iterations);
    seconds.push_back(result.seconds);
    total.push_back(relaxed.seconds + result.seconds);
    w.relaxed.converged = w.relaxed.converged && relaxed.converged();
    w.final.converged = w.final.converged && result.converged();
  }
  w.relaxed.iterations = median(relaxed_iterations);
  w.relaxed.seconds = median(relaxed_seconds);
  w.final.iterations = median(iterations);
  w.final.seconds = median(seconds);
  w.total = median(total);
  return w;
}

std::shared_ptr<const kleg::Scenario> load(const std::string& path, const std::vector<std::string>& overrides = {}) {
  return std::make_shared<kleg::Scenario>(kleg::loadScenarioFile(path, overrides));
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  kleg::bench::CommandLine command_line("kleg_bench_models", kAbout);
  if (const int status = command_line.repeats(repeats).parse(argc, argv); status >= 0) return status;
  const std::string examples = KLEG_EXAMPLES_DIR;
  try {
    if (*KLEG_JUMP_PLUGIN) kleg::loadPhasePlugin(KLEG_JUMP_PLUGIN, kleg::SourceLocation{"--plugin", 0});
    std::printf("kleg_bench_models, each scenario's own solver, medians of %d solves\n\n", repeats);

    // (a) The trot, centroidal against rigid_body.
    const std::string trot = examples + "/quadruped_trot.yaml";
    const PlanningProblem centroidal = kleg::assemble(load(trot));
    const PlanningProblem rigid =
        kleg::assemble(load(trot, {"model=rigid_body", "robot.inertia=[0.5, 1.3, 1.6]"}));
    const Figures c = solveRepeatedly(centroidal, repeats);
    const Figures r = solveRepeatedly(rigid, repeats);
    std::printf("(a) quadruped_trot     %-11s %6s %6s %5s %9s\n", "model", "vars", "cons", "iter", "solve[s]");
    std::printf("                       %-11s %6d %6d %5.0f %9.4f%s\n", "centroidal", centroidal.problem.variableCount(),
                centroidal.problem.constraintCount(), c.iterations, c.seconds, c.converged ? "" : "  NOT CONVERGED");
    std::printf("                       %-11s %6d %6d %5.0f %9.4f%s\n", "rigid_body", rigid.problem.variableCount(),
                rigid.problem.constraintCount(), r.iterations, r.seconds, r.converged ? "" : "  NOT CONVERGED");
    std::printf("    rigid / centroidal solve time %.2f (target <= 2), rigid iterations %.0f (target <= 30)\n\n",
                r.seconds / c.seconds, r.iterations);

    // (b) The turn on the spot.
    const PlanningProblem turn = kleg::assemble(load(examples + "/quadruped_turn.yaml"));
    const Figures t = solveRepeatedly(turn, repeats);
    std::printf("(b) quadruped_turn (90 deg on the spot, rigid_body): %.0f iterations (target <= 30), %.4f s%s\n\n",
                t.iterations, t.seconds, t.converged ? "" : "  NOT CONVERGED");

    // (c) Every example, cold and warm-started.
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(examples))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::printf("(c) %-22s %-11s | %5s %9s | %8s %9s | %5s %9s | %9s\n", "example", "model", "cold", "solve[s]",
                "pm iter", "pm[s]", "warm", "solve[s]", "pm+warm");
    for (const auto& file : files) {
      const auto scenario = load(file.string());
      if (scenario->model == kleg::Model::point_mass) continue;
      const PlanningProblem cold_problem = kleg::assemble(scenario);
      std::vector<PlanningProblem> both = kleg::assembleModels(scenario, {kleg::Model::point_mass, scenario->model});
      const Figures cold = solveRepeatedly(cold_problem, repeats);
      const WarmFigures warm = warmRepeatedly(both, repeats);
      const bool ok = cold.converged && warm.relaxed.converged && warm.final.converged;
      std::printf("    %-22s %-11s | %5.0f %9.4f | %8.0f %9.4f | %5.0f %9.4f | %9.4f%s\n",
                  file.stem().string().c_str(), kleg::modelName(scenario->model), cold.iterations, cold.seconds,
                  warm.relaxed.iterations, warm.relaxed.seconds, warm.final.iterations, warm.final.seconds, warm.total,
                  ok ? "" : "  NOT CONVERGED");
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kleg_bench_models: %s\n", e.what());
    return 2;
  }
  return 0;
}
