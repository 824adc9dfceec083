/// kleg simulate's speed (docs/simulate.md): the real-time factor of each
/// controller on a plan, the whole-body QP and the joint PD baseline, the
/// model built once per run and the settle and the plan stepped at 1 kHz;
/// the median of several runs, and the QP's median and worst step.
/// Default: examples/go2_trot.yaml, planned first with the kleg binary.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_command_line.h"
#include "bench_statistics.h"
#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation.h"
#include "kleg/tools/simulate/simulation_plan.h"

namespace {

constexpr const char* kAbout = "Stepping a plan in MuJoCo: wall time and real-time factor.";
constexpr int kRuns = 5;

/// Plans examples/go2_trot.yaml into `out`; its solution.json.
std::string planGo2(const std::filesystem::path& out) {
  const std::string scenario = std::string(KLEG_EXAMPLES_DIR) + "/go2_trot.yaml";
  const std::string command = std::string(KLEG_BINARY) + " plan '" + scenario + "' --quiet --no-plots --out '" +
                              out.string() + "' > /dev/null";
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::fprintf(stderr, "kleg_bench_simulate: %s exited with %d\n", command.c_str(), WEXITSTATUS(status));
    std::exit(1);
  }
  return (out / "solution.json").string();
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::string solution;
  const fs::path out = fs::temp_directory_path() / ("kleg_bench_simulate_" + std::to_string(::getpid()));
  kleg::bench::CommandLine command_line("kleg_bench_simulate", kAbout);
  command_line.option("solution", solution, "a plan's solution.json (default: examples/go2_trot.yaml planned)");
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  if (solution.empty()) solution = planGo2(out);
  try {
    const kleg::simulate::SimulationPlan plan = kleg::simulate::readSimulationPlan(solution);
    using kleg::simulate::Controller;
    for (const Controller controller : {Controller::kWholeBody, Controller::kJointPd}) {
      kleg::simulate::SimulateOptions options;
      options.controller = controller;
      options.validate(plan);
      std::vector<double> factors, walls, qp_median;
      kleg::simulate::SimulationRun last;
      double qp_worst = 0.0;
      for (int r = 0; r < kRuns; ++r) {
        last = kleg::simulate::simulatePlan(plan, plan.urdf, options);
        factors.push_back(last.summary.real_time_factor);
        walls.push_back(last.summary.wall_seconds);
        qp_median.push_back(last.qp.median_seconds);
        qp_worst = std::max(qp_worst, last.qp.max_seconds);
      }
      const bool wbc = controller == Controller::kWholeBody;
      if (wbc)
        std::printf("%s: %zu joints, %.2f s simulated (settle %.2f s) in %ld steps at %.4g Hz\n", solution.c_str(),
                    plan.joints.size(), last.summary.simulated_seconds, last.summary.settle_seconds, last.summary.steps,
                    options.rate);
      std::printf("%-9s stepping: median %.3f s of wall time over %d runs: %.1fx real time (fastest %.1fx)\n",
                  wbc ? "wbc:" : "joint pd:", kleg::bench::median(walls), kRuns, kleg::bench::median(factors),
                  *std::max_element(factors.begin(), factors.end()));
      if (wbc)
        std::printf("          QP per step: median %.1f us, worst %.1f us over %d runs; %ld of %ld without solution\n",
                    1e6 * kleg::bench::median(qp_median), 1e6 * qp_worst, kRuns, last.qp.failures, last.qp.solves);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kleg_bench_simulate: %s\n", e.what());
    fs::remove_all(out);
    return 2;
  }
  fs::remove_all(out);
  return 0;
}
