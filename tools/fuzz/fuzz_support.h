#pragma once
/// What the fuzz targets share: a parsed scenario is loaded, assembled (with
/// the terrain pass when planner.enabled) and evaluated once at its initial
/// guess. Bad input must end as an InputError, which the targets catch; any
/// other exception, a crash, undefined behaviour or a leak is a finding.

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "kleg/core/input/config_node.h"
#include "kleg/core/modules/module_library.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/terrain_pass/waypoint_search.h"
#include "kleg/phases/scenario_loader.h"

namespace kleg::fuzz {

/// Problems above this are valid but slow to assemble; the size limit itself
/// (gait.dt) is checked by the loader before this.
constexpr int kMaxAssembledIntervals = 4000;
constexpr int kMaxAssembledLegs = 64;

/// [s] the terrain pass (OMPL) plans for planner.time_limit; a fuzzed input
/// gets this much, so that a run is not one long search.
inline const char* const kPlannerTimeLimit = "0.02";

/// A block that throws or breaks its pattern is a finding; values that are
/// not finite are not (extreme valid input reaches them).
inline void expectNoBug(const EvaluationStatus& status) {
  using Kind = EvaluationStatus::Kind;
  if (status.kind() != Kind::kThrew && status.kind() != Kind::kEntryCount) return;
  std::fprintf(stderr, "%s\n", status.message().c_str());
  std::abort();
}

inline void evaluateAtInitialGuess(const Problem& problem) {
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

/// Loads, assembles and evaluates `root`; throws InputError on bad input.
inline void loadAndAssemble(ConfigNode root) {
  // The OMPL search is compiled into the fuzzers, not opened as libkleg_ompl.
  static const bool provided = [] {
    provideModuleSymbol(waypointSearchLibrary(), kWaypointSearchEntry, reinterpret_cast<void*>(&kleg_make_waypoint_search));
    return true;
  }();
  (void)provided;
  // A plugin is a shared library that kleg loads and runs: not for random input.
  if (root.has("plugins")) return;
  if (root.has("planner") && root["planner"].isMap()) root.override("planner.time_limit", kPlannerTimeLimit);
  auto scenario = std::make_shared<const Scenario>(loadScenario(root));
  if (scenario->gait.intervalCount() > kMaxAssembledIntervals || scenario->robot.legCount() > kMaxAssembledLegs)
    return;
  const PlanningProblem assembled = assemble(scenario);
  evaluateAtInitialGuess(assembled.problem);
}

}  // namespace kleg::fuzz
