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
/// iterations a better guess of P could save. With --starts, per grid also
/// the swing rows the guess and the optimum hold, and the iterations from
/// the drawn plan's optimum: whether the guess of P or that of the rest
/// stands between the start and the optimum.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/blocks/foot_box_constraint.h"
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

/// The problem's initial guess with the blocks named `prefixes` taken from `x`.
Eigen::VectorXd guessWithBlocksOf(const kleg::Problem& problem, const Eigen::VectorXd& x,
                                  const std::vector<std::string>& prefixes) {
  Eigen::VectorXd guess = problem.initialGuess();
  for (const kleg::VariableBlock& block : problem.variableBlocks())
    for (const std::string& prefix : prefixes)
      if (block.name.rfind(prefix, 0) == 0) guess.segment(block.offset, block.size) = x.segment(block.offset, block.size);
  return guess;
}

/// One swing block's rows at the guess and at the optimum. The optimum
/// holds a row whose multiplier exceeds kHeld; the guess holds one within
/// kGuessHeld [m] of a bound (it keeps them kSwingGuessMargin inside).
struct SwingRows {
  static constexpr double kHeld = 1e-3, kGuessHeld = 0.004;
  int rows = 0, held = 0, guess_held = 0, guess_only = 0, violated = 0;
  double worst = 0.0, y_optimum = 0.0, y_guess = 0.0;
  int held_lift_off = 0;      ///< of `held`, rows on S_lift at a lift-off knot
  double y_lift_off = 0.0;    ///< their largest multiplier at the optimum
  double worst_lift_off = 0.0;  ///< how far the guess leaves their bounds [m]
};

/// Per row of the swing reachability block: whether it bounds S_lift at a
/// lift-off knot (not a P); the rows follow airFeet, three per foot.
std::vector<char> liftOffRows(const kleg::Layout& layout) {
  std::vector<char> lift_off;
  std::vector<char> is_swing;
  for (const int p : layout.swing)
    if (p >= 0) {
      if (is_swing.size() <= static_cast<std::size_t>(p)) is_swing.resize(static_cast<std::size_t>(p) + 1, 0);
      is_swing[static_cast<std::size_t>(p)] = 1;
    }
  for (const kleg::KnotFeet& knot : kleg::airFeet(layout))
    for (const int foot : knot.feet) {
      const bool p = static_cast<std::size_t>(foot) < is_swing.size() && is_swing[static_cast<std::size_t>(foot)];
      lift_off.insert(lift_off.end(), 3, p ? 0 : 1);
    }
  return lift_off;
}

SwingRows swingRows(const kleg::Problem& problem, std::size_t block, const Eigen::VectorXd& g_guess,
                    const Eigen::VectorXd& y_optimum, const std::vector<char>& lift_off) {
  SwingRows rows;
  const int first = problem.constraintOffset(block);
  rows.rows = problem.constraintBlocks()[block]->rows();
  const Eigen::VectorXd& y_guess = problem.initialMultipliers();
  for (int r = first; r < first + rows.rows; ++r) {
    const double gap = std::min(g_guess[r] - problem.constraintLower()[r], problem.constraintUpper()[r] - g_guess[r]);
    const bool held = std::abs(y_optimum[r]) > SwingRows::kHeld, guess_held = gap <= SwingRows::kGuessHeld;
    if (held && static_cast<std::size_t>(r - first) < lift_off.size() && lift_off[static_cast<std::size_t>(r - first)]) {
      ++rows.held_lift_off;
      rows.y_lift_off = std::max(rows.y_lift_off, std::abs(y_optimum[r]));
      rows.worst_lift_off = std::max(rows.worst_lift_off, -gap);
    }
    rows.held += held;
    rows.guess_held += held && guess_held;
    rows.guess_only += !held && guess_held;
    if (gap < 0.0) ++rows.violated, rows.worst = std::max(rows.worst, -gap);
    rows.y_optimum = std::max(rows.y_optimum, std::abs(y_optimum[r]));
    rows.y_guess = std::max(rows.y_guess, std::abs(y_guess[r]));
  }
  return rows;
}

/// The optimized problem's start with every variable, row and bound
/// multiplier the drawn problem has taken from its optimum (matched by
/// block name, the rows by block order, which the swing blocks only extend),
/// P and the swing rows' multipliers from the guess.
kleg::StartPoint startFromDrawn(const kleg::Problem& optimized, const kleg::Problem& drawn,
                                const kleg::SolverResult& optimum) {
  kleg::StartPoint start;
  start.x = optimized.initialGuess();
  start.lower_multipliers = Eigen::VectorXd::Zero(optimized.variableCount());
  start.upper_multipliers = Eigen::VectorXd::Zero(optimized.variableCount());
  for (const kleg::VariableBlock& to : optimized.variableBlocks())
    for (const kleg::VariableBlock& from : drawn.variableBlocks())
      if (from.name == to.name && from.size == to.size) {
        start.x.segment(to.offset, to.size) = optimum.x.segment(from.offset, from.size);
        if (optimum.lower_multipliers.size() == 0) continue;
        start.lower_multipliers.segment(to.offset, to.size) = optimum.lower_multipliers.segment(from.offset, from.size);
        start.upper_multipliers.segment(to.offset, to.size) = optimum.upper_multipliers.segment(from.offset, from.size);
      }
  start.row_multipliers = optimized.initialMultipliers();
  if (optimum.row_multipliers.size() == drawn.constraintCount())
    start.row_multipliers.head(drawn.constraintCount()) = optimum.row_multipliers;
  start.barrier = optimum.barrier;
  return start;
}

/// Whether the optimized problem's blocks begin with the drawn one's.
bool rowsAlign(const kleg::Problem& optimized, const kleg::Problem& drawn) {
  if (drawn.constraintBlocks().size() > optimized.constraintBlocks().size()) return false;
  for (std::size_t b = 0; b < drawn.constraintBlocks().size(); ++b)
    if (drawn.constraintBlocks()[b]->name() != optimized.constraintBlocks()[b]->name()) return false;
  return true;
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
  bool starts = false;
  kleg::bench::CommandLine command_line("kleg_bench_swing", kAbout);
  command_line.scenario(scenario_path).repeats(repeats).solver(solver_name).steps(steps).overrides(overrides);
  command_line.flag("--starts", starts, "also the swing rows at the guess and at the optimum, and the iterations "
                                        "from the drawn optimum");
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
  if (!starts) return 0;
  // How much of the iterations a start nearer the optimum could save, block
  // family by block family: the primal part of the start alone.
  std::printf("optimized, iterations from the optimum's: %8s %6s %12s %12s %12s %12s %12s %12s\n", "dt", "guess", "com",
              "+ lin_mom", "+ footholds", "+ ang_mom", "+ forces", "+ swings");
  for (const Grid& grid : grids) {
    const Case& c = grid.cases[1];
    if (!c.last.usable()) continue;
    std::vector<std::string> prefixes;
    std::string cells;
    for (const char* name : {"com", "lin_mom", "foothold", "ang_mom", "force", "swing"}) {
      prefixes.push_back(name);
      kleg::StartPoint start;
      start.x = guessWithBlocksOf(c.pp.problem, c.last.x, prefixes);
      char cell[32];
      std::snprintf(cell, sizeof cell, " %12d", solver->solveFrom(c.pp.problem, c.options, start).iterations);
      cells += cell;
    }
    std::printf("%40s %8s %6.0f %s\n", "", grid.dt.c_str(), median(c.iterations), cells.c_str());
  }

  std::printf("optimized, the swing rows (held at the optimum: |y| > %g; by the guess: within %g m of a bound):\n",
              SwingRows::kHeld, SwingRows::kGuessHeld);
  std::printf("%8s %-20s %6s %5s %11s %11s %9s %8s %12s %10s %9s %12s %8s\n", "dt", "block", "rows", "held",
              "guess too", "guess only", "violated", "by[m]", "|y| optimum", "|y| guess", "lift-off", "|y| lift-off",
              "by[m]");
  for (const Grid& grid : grids) {
    const Case& c = grid.cases[1];
    const kleg::Problem& problem = c.pp.problem;
    if (!c.last.usable() || c.last.row_multipliers.size() != problem.constraintCount()) continue;
    Eigen::VectorXd g(problem.constraintCount());
    if (!problem.constraints(problem.initialGuess().data(), g.data()).ok()) continue;
    for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b) {
      const std::string& name = problem.constraintBlocks()[b]->name();
      if (name.rfind("swing", 0) != 0) continue;
      const bool box = name == "swing reachability";
      const SwingRows rows =
          swingRows(problem, b, g, c.last.row_multipliers, box ? liftOffRows(c.pp.layout) : std::vector<char>{});
      std::printf("%8s %-20s %6d %5d %11d %11d %9d %8.4f %12.3g %10.3g %9d %12.3g %8.4f\n", grid.dt.c_str(),
                  name.c_str(), rows.rows, rows.held, rows.guess_held, rows.guess_only, rows.violated, rows.worst,
                  rows.y_optimum, rows.y_guess, rows.held_lift_off, rows.y_lift_off, rows.worst_lift_off);
    }
  }
  std::printf("optimized, iterations from the drawn optimum: %8s %6s %6s %14s %15s\n", "dt", "drawn", "x", "x, multipliers",
              "objective");
  for (const Grid& grid : grids) {
    const Case &drawn = grid.cases[0], &optimized = grid.cases[1];
    if (!drawn.last.usable() || !rowsAlign(optimized.pp.problem, drawn.pp.problem)) continue;
    const kleg::StartPoint start = startFromDrawn(optimized.pp.problem, drawn.pp.problem, drawn.last);
    kleg::StartPoint only_x;
    only_x.x = start.x;
    const kleg::SolverResult from_x = solver->solveFrom(optimized.pp.problem, optimized.options, only_x);
    std::string with_multipliers = "-";
    if (solver->takesMultipliers() && start.row_multipliers.size() > 0)
      with_multipliers =
          std::to_string(solver->solveFrom(optimized.pp.problem, optimized.options, start).iterations);
    std::printf("%45s %8s %6.0f %6d %14s %15.10g\n", "", grid.dt.c_str(), median(drawn.iterations), from_x.iterations,
                with_multipliers.c_str(), from_x.objective);
  }
  // A cheap drawn solve as the start, counted in the optimized solve's time.
  std::printf("optimized, from a drawn solve to a loose tolerance: %8s %9s %6s %6s %6s %10s %10s %10s %15s\n", "dt",
              "tolerance", "drawn", "x", "x, y", "cpu x[s]", "cpu x,y[s]", "cpu own[s]", "objective");
  for (const Grid& grid : grids) {
    const Case &drawn = grid.cases[0], &optimized = grid.cases[1];
    if (!rowsAlign(optimized.pp.problem, drawn.pp.problem)) continue;
    for (const double tolerance : {1e-1, 1e-2, 1e-3, 1e-4}) {
      kleg::SolverOptions loose = drawn.options;
      loose.tolerance = tolerance;
      double t0 = processSeconds();
      const kleg::SolverResult cheap = solver->solve(drawn.pp.problem, loose);
      const double cheap_cpu = processSeconds() - t0;
      const kleg::StartPoint start = startFromDrawn(optimized.pp.problem, drawn.pp.problem, cheap);
      kleg::StartPoint only_x;
      only_x.x = start.x;
      t0 = processSeconds();
      const kleg::SolverResult from_x = solver->solveFrom(optimized.pp.problem, optimized.options, only_x);
      const double x_cpu = processSeconds() - t0;
      t0 = processSeconds();
      const kleg::SolverResult from_xy = solver->solveFrom(optimized.pp.problem, optimized.options, start);
      const double xy_cpu = processSeconds() - t0;
      t0 = processSeconds();
      solver->solve(optimized.pp.problem, optimized.options);
      const double plain_cpu = processSeconds() - t0;
      std::printf("%50s %8s %9.0e %6d %6d %6d %10.4f %10.4f %10.4f %15.10g %s\n", "", grid.dt.c_str(), tolerance,
                  cheap.iterations, from_x.iterations, from_xy.iterations, cheap_cpu + x_cpu, cheap_cpu + xy_cpu,
                  plain_cpu, from_xy.objective, kleg::statusName(from_xy.status));
    }
  }
  return 0;
}
