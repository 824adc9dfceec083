/// kleg-ipm per iteration against a build of other code, side by side in one run:
///   kleg_bench_baseline --baseline PATH [--bench PATH] [SCENARIO.yaml] [--rounds R] [--solves K] [--dt a,b]
/// Runs this build's kleg_bench (--bench) and another kleg_bench program
/// (--baseline: built from an earlier commit, say, in a git worktree), taking
/// turns round after round on every grid, and Ipopt from this build in the
/// same rounds. Each solver runs in two processes per round and grid, one of
/// K solves and one of a single solve; their CPU times (wait4) differ by
/// K − 1 repeated solves, so the figure needs nothing of the programs'
/// printing but the iteration count, and the start, the assembly and the
/// first solve's analysis drop out. Prints per grid the medians over the
/// rounds of the CPU time per iteration and the ratios of this build to the
/// baseline and to Ipopt.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_command_line.h"
#include "bench_process.h"
#include "bench_statistics.h"

#ifndef KLEG_BENCH_BINARY
#define KLEG_BENCH_BINARY "kleg_bench"
#endif

namespace {

namespace fs = std::filesystem;
using kleg::bench::median;

constexpr const char* kAbout = "kleg-ipm per iteration against another build's kleg_bench, interleaved, with Ipopt.";
constexpr int kIpoptSolves = 3;  ///< Ipopt's K: its solves are long enough

/// One program and solver, on every grid: CPU seconds per iteration, per round.
struct Contender {
  std::string label, program, solver;
  int solves;
  std::vector<std::vector<double>> per_iteration;  ///< [grid][round]
  std::vector<double> iterations;                  ///< [grid], of the last round
};

/// The iterations kleg_bench printed for `solver` on grid `dt`; −1 if none.
double printedIterations(const fs::path& output, const std::string& dt, const std::string& solver) {
  std::ifstream in(output);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string grid, knots, vars, cons, name, iterations;
    if (fields >> grid >> knots >> vars >> cons >> name >> iterations && grid == dt && name == solver)
      return std::atof(iterations.c_str());
  }
  return -1.0;
}

/// The CPU time of one run of `contender` with `solves` solves on `dt`, and its iterations.
bool runOnce(const Contender& contender, const std::string& scenario, const std::string& dt, int solves,
             const fs::path& output, double& cpu, double& iterations) {
  const kleg::bench::ProcessRun run = kleg::bench::runProcess(
      {contender.program, scenario, "--dt", dt, "--solver", contender.solver, "--repeats", std::to_string(solves)},
      output.string());
  iterations = printedIterations(output, dt, contender.solver);
  if (run.status != 0 || iterations <= 0.0) {
    std::fprintf(stderr, "kleg_bench_baseline: %s --dt %s --solver %s exited with %d\n", contender.program.c_str(),
                 dt.c_str(), contender.solver.c_str(), run.status);
    return false;
  }
  cpu = run.cpu;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string bench = KLEG_BENCH_BINARY, baseline, scenario = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  std::vector<std::string> steps{"0.02", "0.005"};
  int rounds = 7;
  double solves = 21;
  kleg::bench::CommandLine command_line("kleg_bench_baseline", kAbout);
  command_line.scenario(scenario).repeats(rounds).steps(steps)
      .option("--bench", bench, "this build's kleg_bench")
      .option("--baseline", baseline, "another build's kleg_bench, timed interleaved with the first")
      .option("--solves", solves, "kleg-ipm's solves in the longer process of a round (at least 2)");
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  if (baseline.empty() || solves < 2) {
    std::fprintf(stderr, "kleg_bench_baseline: --baseline PATH is needed, and --solves at least 2\n");
    return 2;
  }
  const int k = static_cast<int>(solves);
  std::vector<Contender> contenders{{"kleg-ipm", bench, "kleg-ipm", k, {}, {}},
                                    {"baseline", baseline, "kleg-ipm", k, {}, {}},
                                    {"ipopt", bench, "ipopt", kIpoptSolves, {}, {}}};
  for (Contender& c : contenders) c.per_iteration.resize(steps.size()), c.iterations.resize(steps.size());

  const fs::path output = fs::temp_directory_path() / ("kleg_bench_baseline_" + std::to_string(getpid()));
  for (int r = 0; r < rounds; ++r)
    for (std::size_t g = 0; g < steps.size(); ++g)
      for (Contender& c : contenders) {
        double cpu_many = 0.0, cpu_one = 0.0, iterations = 0.0, iterations_one = 0.0;
        if (!runOnce(c, scenario, steps[g], c.solves, output, cpu_many, iterations) ||
            !runOnce(c, scenario, steps[g], 1, output, cpu_one, iterations_one)) {
          fs::remove(output);
          return 1;
        }
        c.per_iteration[g].push_back((cpu_many - cpu_one) / (c.solves - 1) / iterations);
        c.iterations[g] = iterations;
      }
  fs::remove(output);

  std::printf("kleg-ipm against a baseline, CPU per iteration of a repeated solve, medians of %d rounds; %s\n", rounds,
              scenario.c_str());
  std::printf("%8s %10s %6s %14s %12s %10s\n", "dt", "program", "iter", "cpu/iter[ms]", "×baseline", "×ipopt");
  for (std::size_t g = 0; g < steps.size(); ++g) {
    const double base = median(contenders[1].per_iteration[g]), ipopt = median(contenders[2].per_iteration[g]);
    for (const Contender& c : contenders) {
      const double mine = median(c.per_iteration[g]);
      std::printf("%8s %10s %6.0f %14.4f %12.3f %10.3f\n", steps[g].c_str(), c.label.c_str(), c.iterations[g],
                  1e3 * mine, mine / base, mine / ipopt);
    }
  }
  std::printf("kleg_bench: %s\nbaseline: %s\n", bench.c_str(), baseline.c_str());
  return 0;
}
