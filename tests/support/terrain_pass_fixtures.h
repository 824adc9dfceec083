#pragma once
/// Scenarios with the terrain pass on, and the one-liners the terrain-pass
/// tests share: its seed, a quiet Ipopt solve with the plan, and an expected
/// InputError.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "kleg/core/output/plan.h"
#include "kleg/core/input/error.h"
#include "kleg/core/terrain_pass/terrain_pass.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {

/// RRTConnect stops at its first path, so a generous limit costs nothing where
/// a path exists and keeps slow builds (sanitizers, a loaded machine) from
/// timing out.
inline const std::string kPlanner = "{enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}";

/// kPlanner with more keys, e.g. "max_body_slope: 0.5", and its own time limit [s].
inline std::string plannerWith(const std::string& keys, double time_limit = 2.0) {
  return "{enabled: true, planner: RRTConnect, time_limit: " + std::to_string(time_limit) + ", seed: 1" +
         (keys.empty() ? "" : ", " + keys) + "}";
}

/// A quadruped trotting with the terrain pass on: settle 0.2 + cycles × 0.4 +
/// settle 0.2 at dt 0.05.
inline std::string passScenario(const std::string& environment, const std::string& goal, int cycles,
                                const std::string& planner = kPlanner) {
  return quadrupedRobot() + "environment: " + environment + "\n" +
         "task: {start: [0.0, 0.0], goal: " + goal + "}\n"
         "gait:\n  dt: 0.05\n  pattern: {type: trot, cycles: " + std::to_string(cycles) +
         ", swing: 0.2, stance: 0.0, settle: 0.2}\n"
         "planner: " + planner + "\n";
}

/// The terrain pass's seed for the schedule assemble() would build.
/// The text of examples/NAME.
inline std::string exampleText(const std::string& name) {
  std::ifstream in(std::string(KLEG_EXAMPLES_DIR) + "/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline Seed passSeed(const Scenario& s) { return terrainPassSeed(s, scheduleOf(s)); }

struct Solved {
  PlanningProblem problem;
  SolverResult result;
  Plan plan;
};

inline Solved solve(const std::string& yaml) {
  PlanningProblem pp = problemFrom(yaml);
  SolverResult result = solveQuietly(pp);
  Plan plan = extractPlan(pp, result.x);
  return {std::move(pp), std::move(result), std::move(plan)};
}

/// Distance from p to the nearest no-go region of the scenario [m].
inline double nearestRegion(const Scenario& s, const Eigen::Vector3d& p) {
  double nearest = kInfinity;
  for (const NoGoRegion& region : s.environment.no_go) nearest = std::min(nearest, region.distance(p.x(), p.y()));
  return nearest;
}

/// Assembling `yaml` throws an InputError whose message holds `words`.
inline void expectInputError(const std::string& yaml, const std::string& words) {
  try {
    problemFrom(yaml);
    ADD_FAILURE() << "no InputError; expected one saying '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

}  // namespace kleg::test
