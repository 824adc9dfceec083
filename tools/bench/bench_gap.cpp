/// Benchmark of the whole `kleg plan` process over a gap, terrain pass included:
///   kleg_bench_gap [SCENARIO.yaml[:SOLVER] …] [--repeats R] [--kleg PATH]
/// Runs `kleg plan SCENARIO --no-plots --quiet [--solver SOLVER]` R times (5
/// by default) for each scenario (by default gap.yaml, the baseline,
/// gap_wide.yaml, and gap_wide.yaml with Ipopt), the scenarios taking turns on every repeat so that a change of load hits all
/// of them, and prints side by side the medians of the process's wall time,
/// of the terrain pass (summary.txt's line), of the setup (reading, pass and
/// assembly) and of the solve (solution.json), with the iterations and the
/// objective of the last run. Beside the 0.3 s target it prints the median
/// of gap_flying_trot.yaml (the timing the pass searched) and beside the
/// 0.1 s target that of the refusal of gap_wide.yaml's trot without flights at
/// Δt 0.02 over 0.40 m (tests/corpus/bad/gap_plain_trot_too_wide.yaml),
/// refused before any solve.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench_command_line.h"
#include "bench_process.h"
#include "bench_statistics.h"

#ifndef KLEG_BINARY
#define KLEG_BINARY "kleg"
#endif

namespace {

constexpr const char* kAbout = "Whole `kleg plan` runs over a gap, terrain pass included: gap_wide against gap.yaml.";

using kleg::bench::median;

int run(const std::vector<std::string>& argv) { return kleg::bench::runProcess(argv).status; }

constexpr double kPlanTarget = 0.3;     ///< the 0.5 m gap plan, whole process [s]
constexpr double kRefusalTarget = 0.1;  ///< the geometric refusal [s]

namespace fs = std::filesystem;

/// The seconds of summary.txt's "terrain pass: … in X s; …" line; 0 without one.
double terrainPassSeconds(const fs::path& summary) {
  std::ifstream in(summary);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("terrain pass:", 0) != 0) continue;
    const std::size_t in_at = line.find(" in "), end = line.find(" s;");
    if (in_at != std::string::npos && end != std::string::npos && end > in_at)
      return std::atof(line.substr(in_at + 4, end - in_at - 4).c_str());
  }
  return 0.0;
}

struct Runs {
  std::string scenario;
  std::string solver_option;  ///< --solver's value, empty for the scenario's
  std::vector<double> process, pass, setup, solve;
  int iterations = 0;
  double objective = 0.0;
  std::string solver;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios;
  int repeats = 5;
  std::string kleg = KLEG_BINARY;
  kleg::bench::CommandLine command_line("kleg_bench_gap", kAbout);
  command_line.option("scenarios", scenarios, "SCENARIO.yaml[:SOLVER], each planned by `kleg plan`")
      .repeats(repeats)
      .option("--kleg", kleg, "the kleg program");
  if (const int status = command_line.parse(argc, argv); status >= 0) return status;
  const std::string examples = KLEG_EXAMPLES_DIR;
  if (scenarios.empty())
    scenarios = {examples + "/gap.yaml", examples + "/gap_wide.yaml", examples + "/gap_wide.yaml:ipopt",
                 examples + "/gap_flying_trot.yaml"};

  const fs::path out = fs::temp_directory_path() / ("kleg_bench_gap_" + std::to_string(getpid()));
  const fs::path refused = fs::path(examples) / ".." / "tests" / "corpus" / "bad" / "gap_plain_trot_too_wide.yaml";
  std::vector<double> refusal;
  std::vector<Runs> runs;
  for (const std::string& s : scenarios) {
    const std::size_t colon = s.rfind(':');
    const bool named = colon != std::string::npos && s.find('/', colon) == std::string::npos;
    runs.push_back(Runs{named ? s.substr(0, colon) : s, named ? s.substr(colon + 1) : "", {}, {}, {}, {}, 0, 0.0, ""});
  }
  for (int r = 0; r < repeats; ++r) {
    const auto refusal_start = std::chrono::steady_clock::now();
    const int refusal_status = run({kleg, "plan", refused.string(), "--out", out.string(), "--no-plots", "--quiet"});
    refusal.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - refusal_start).count());
    if (refusal_status != 2) {
      std::fprintf(stderr, "kleg_bench_gap: the plain trot over 0.40 m exited with %d, not 2\n", refusal_status);
      return 1;
    }
    for (Runs& scenario : runs) {
      const auto start = std::chrono::steady_clock::now();
      std::vector<std::string> command{kleg, "plan", scenario.scenario, "--out", out.string(), "--no-plots", "--quiet"};
      if (!scenario.solver_option.empty()) command.insert(command.end(), {"--solver", scenario.solver_option});
      const int status = run(command);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (status != 0) {
        std::fprintf(stderr, "kleg_bench_gap: %s plan %s exited with %d\n", kleg.c_str(), scenario.scenario.c_str(),
                     status);
        fs::remove_all(out);
        return 1;
      }
      std::ifstream in(out / "solution.json");
      const nlohmann::json solution = nlohmann::json::parse(in);
      scenario.process.push_back(seconds);
      scenario.pass.push_back(terrainPassSeconds(out / "summary.txt"));
      scenario.setup.push_back(solution.at("setup_seconds").get<double>());
      scenario.solve.push_back(solution.at("solve_seconds").get<double>());
      scenario.iterations = solution.at("iterations").get<int>();
      scenario.objective = solution.at("objective").get<double>();
      scenario.solver = solution.at("solver").get<std::string>();
    }
  }
  fs::remove_all(out);

  std::printf("kleg plan --no-plots --quiet, medians of %d runs (the first scenario is the baseline)\n", repeats);
  std::printf("%-20s %-9s %10s %10s %12s %10s %10s %14s\n", "scenario", "solver", "process s", "pass s",
              "setup s", "solve s", "iterations", "objective");
  for (const Runs& scenario : runs)
    std::printf("%-20s %-9s %10.4f %10.4f %12.4f %10.4f %10d %14.6f\n",
                fs::path(scenario.scenario).filename().string().c_str(), scenario.solver.c_str(),
                median(scenario.process), median(scenario.pass), median(scenario.setup), median(scenario.solve),
                scenario.iterations, scenario.objective);
  for (const Runs& scenario : runs)
    if (fs::path(scenario.scenario).filename() == "gap_flying_trot.yaml" && scenario.solver_option.empty())
      std::printf("gap_flying_trot.yaml, the 0.5 m gap: %.4f s (target under %.1f s: %s)\n", median(scenario.process),
                  kPlanTarget, median(scenario.process) < kPlanTarget ? "met" : "missed");
  std::printf("plain trot over 0.40 m at dt 0.02, refused: %.4f s (target under %.1f s: %s)\n", median(refusal),
              kRefusalTarget, median(refusal) < kRefusalTarget ? "met" : "missed");
  return 0;
}
