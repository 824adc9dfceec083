/// libFuzzer target for the scenario loader: the input is read as a scenario
/// file, loaded, assembled (with the terrain pass when planner.enabled) and
/// evaluated once at its initial guess. Bad input must end as an InputError;
/// any other exception, a crash, undefined behaviour or a leak is a finding.
///
///   tools/ci/fuzz.sh                      # build and run for a bounded time
///   build-fuzz/tools/fuzz/fuzz_scenario CORPUS_DIR -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/input/error.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/phases/scenario_loader.h"

namespace {

/// Longer inputs only repeat what short ones reach, more slowly.
constexpr std::size_t kMaxInputBytes = 16384;
/// Problems above this are valid but slow to assemble; the size limit itself
/// (gait.dt) is checked by the loader before this.
constexpr int kMaxAssembledIntervals = 4000;
constexpr int kMaxAssembledLegs = 64;

/// [s] the terrain pass (OMPL) plans for planner.time_limit; a fuzzed input
/// gets this much, so that a run is not one long search.
const char* const kPlannerTimeLimit = "0.02";

/// Inputs are read as if they were a file here, so that relative terrain
/// files resolve to the corpus' data files (ragged.csv, truncated.pgm, ...).
const std::string kScenarioPath = std::string(KLEG_FUZZ_DATA_DIR) + "/fuzz_input.yaml";

/// A block that throws or breaks its pattern is a finding, as its exception
/// was before evaluations reported a status; values that are not finite are
/// not (extreme valid input reaches them).
void expectNoBug(const kleg::EvaluationStatus& status) {
  using Kind = kleg::EvaluationStatus::Kind;
  if (status.kind() != Kind::kThrew && status.kind() != Kind::kEntryCount) return;
  std::fprintf(stderr, "%s\n", status.message().c_str());
  std::abort();
}

void evaluateAtInitialGuess(const kleg::Problem& problem) {
  const Eigen::VectorXd& x = problem.initialGuess();
  std::vector<double> g(static_cast<std::size_t>(problem.constraintCount()));
  std::vector<double> gradient(static_cast<std::size_t>(problem.variableCount()));
  std::vector<double> jacobian(static_cast<std::size_t>(problem.jacobianPattern().nonZeros()));
  std::vector<double> hessian(static_cast<std::size_t>(problem.hessianPattern().nonZeros()));
  std::vector<double> multipliers(g.size(), 1.0);
  std::vector<double> residuals(static_cast<std::size_t>(problem.residualCount()));
  double f = 0.0;
  expectNoBug(problem.objective(x.data(), &f));
  expectNoBug(problem.objectiveGradient(x.data(), gradient.data()));
  expectNoBug(problem.constraints(x.data(), g.data()));
  expectNoBug(problem.jacobianValues(x.data(), jacobian.data()));
  expectNoBug(problem.hessianValues(x.data(), 1.0, multipliers.data(), hessian.data()));
  expectNoBug(problem.residuals(x.data(), residuals.data()));
  (void)problem.maxViolation(x.data());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    kleg::ConfigNode root = kleg::ConfigNode::loadString(text, kScenarioPath);
    // A plugin is a shared library that kleg loads and runs: not for random input.
    if (root.has("plugins")) return 0;
    if (root.has("planner") && root["planner"].isMap()) root.override("planner.time_limit", kPlannerTimeLimit);
    auto scenario = std::make_shared<const kleg::Scenario>(kleg::loadScenario(root));
    if (scenario->gait.intervalCount() > kMaxAssembledIntervals || scenario->robot.legCount() > kMaxAssembledLegs)
      return 0;
    const kleg::PlanningProblem assembled = kleg::assemble(scenario);
    evaluateAtInitialGuess(assembled.problem);
  } catch (const kleg::InputError&) {
    // The expected outcome of bad input.
  }
  return 0;
}
