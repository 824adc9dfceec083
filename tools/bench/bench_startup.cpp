/// Benchmark of kleg's start, the whole process of three commands:
///   kleg_bench_startup [--repeats R] [--kleg PATH] [--baseline PATH] [--scenario FILE]
/// `kleg --version`, `kleg check SCENARIO` and `kleg plan SCENARIO
/// --no-plots --quiet` (the default trot unless --scenario), R times each
/// (21 by default), taking turns so that a change of load hits all of them.
/// Prints the medians of the wall time and of the CPU time each process
/// used, beside the targets: 5 ms for the first two, and for the plan twice
/// its solve (solution.json's solve_seconds) plus 5 ms. With --baseline,
/// another kleg program (a build of other code) runs interleaved with the
/// first and its medians are printed beside them.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_command_line.h"
#include "bench_process.h"
#include "bench_statistics.h"

#ifndef KLEG_BINARY
#define KLEG_BINARY "kleg"
#endif

namespace {

namespace fs = std::filesystem;
using kleg::bench::median;

constexpr const char* kAbout = "The whole process of kleg --version, kleg check and kleg plan --no-plots.";
constexpr double kStartTarget = 5e-3;  ///< [s] kleg --version, kleg check
constexpr double kPlanMargin = 5e-3;   ///< [s] the plan's allowance beyond twice its solve

struct Samples {
  std::vector<double> wall, cpu, solve;
};

/// One program's three commands.
struct Program {
  std::string path;
  Samples version, check, plan;
};

bool time(const std::vector<std::string>& command, Samples& samples) {
  const kleg::bench::ProcessRun run = kleg::bench::runProcess(command);
  if (run.status != 0) {
    std::fprintf(stderr, "kleg_bench_startup: %s %s exited with %d\n", command[0].c_str(), command[1].c_str(),
                 run.status);
    return false;
  }
  samples.wall.push_back(run.wall);
  samples.cpu.push_back(run.cpu);
  return true;
}

void print(const char* what, const std::string& program, const Samples& samples, double target) {
  char solve[16] = "";
  if (!samples.solve.empty()) std::snprintf(solve, sizeof solve, "%.2f", 1e3 * median(samples.solve));
  std::printf("%-18s %-10s %9.2f %9.2f %9s %9.2f   %s\n", what, program.c_str(), 1e3 * median(samples.wall),
              1e3 * median(samples.cpu), solve, 1e3 * target, median(samples.wall) < target ? "met" : "missed");
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 21;
  std::string kleg = KLEG_BINARY, baseline, scenario = std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml";
  kleg::bench::CommandLine command_line("kleg_bench_startup", kAbout);
  command_line.repeats(repeats)
      .option("--kleg", kleg, "the kleg program")
      .option("--baseline", baseline, "another kleg program, timed interleaved with the first")
      .option("--scenario", scenario, "the scenario checked and planned");
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;

  // The plan writes into a folder of its own: a writer reads its output
  // folder's parent for a killed writer's leftovers, and a shared temporary
  // folder's thousands of entries would be timed with it.
  const fs::path scratch = fs::temp_directory_path() / ("kleg_bench_startup_" + std::to_string(getpid()));
  const fs::path out = scratch / "out";
  fs::create_directories(scratch);
  std::vector<Program> programs{{kleg, {}, {}, {}}};
  if (!baseline.empty()) programs.push_back({baseline, {}, {}, {}});
  for (int r = 0; r < repeats; ++r) {
    for (Program& p : programs) {
      const bool ran = time({p.path, "--version"}, p.version) && time({p.path, "check", scenario}, p.check) &&
                       time({p.path, "plan", scenario, "--out", out.string(), "--no-plots", "--quiet"}, p.plan);
      if (!ran) {
        fs::remove_all(scratch);
        return 1;
      }
      std::ifstream in(out / "solution.json");
      p.plan.solve.push_back(nlohmann::json::parse(in).at("solve_seconds").get<double>());
    }
  }
  fs::remove_all(scratch);

  std::printf("whole processes, medians of %d runs [ms]; %s\n", repeats, scenario.c_str());
  std::printf("%-18s %-10s %9s %9s %9s %9s\n", "command", "program", "wall", "CPU", "solve", "target");
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const Program& p = programs[i];
    const std::string name = i == 0 ? "kleg" : "baseline";
    print("kleg --version", name, p.version, kStartTarget);
    print("kleg check", name, p.check, kStartTarget);
    print("kleg plan", name, p.plan, 2.0 * median(p.plan.solve) + kPlanMargin);
  }
  for (std::size_t i = 0; i < programs.size(); ++i)
    std::printf("%s: %s\n", i == 0 ? "kleg" : "baseline", programs[i].path.c_str());
  return 0;
}
