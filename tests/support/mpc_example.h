#pragma once
/// The closed loop of examples/quadruped_mpc.yaml as the replanning tests
/// run it: one override, the solver quiet, no deadline (time is the
/// benchmark's business).

#include <memory>
#include <string>

#include "kleg/phases/scenario_loader.h"
#include "kleg/replan/closed_loop.h"

namespace kleg::test {

struct MpcExample {
  std::shared_ptr<const Scenario> scenario;
  SolverOptions options;
  ClosedLoopSettings loop;
  ClosedLoopRun run;
};

/// quadruped_mpc.yaml with `override` (KEY=VALUE), its loop run.
inline MpcExample runMpcExample(const std::string& override) {
  MpcExample example;
  example.scenario = std::make_shared<const Scenario>(
      loadScenarioFile(std::string(KLEG_EXAMPLES_DIR) + "/quadruped_mpc.yaml", {override}));
  example.options = example.scenario->solver;
  example.options.verbose = false;
  example.loop.deadline = 1e9;
  example.run = runClosedLoop(example.scenario, example.options, example.loop);
  return example;
}

}  // namespace kleg::test
