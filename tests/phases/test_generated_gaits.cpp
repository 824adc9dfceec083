/// Generated gaits for K = 1, 2, 4, 6 and 8 legs, planned from the example
/// files with Ipopt: each converges, obeys the physics, and has the contact
/// schedule its pattern promises, interval by interval.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kleg/core/output/plan.h"
#include "kleg/solvers/solver_registry.h"
#include "kleg/phases/scenario_loader.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using Legs = std::vector<int>;

constexpr double kViolationTolerance = 1e-6;

struct Example {
  const char* file;        ///< in KLEG_EXAMPLES_DIR
  int legs;                ///< K
  std::vector<Legs> cycle; ///< legs in contact in each airborne step of one cycle, written out
};

void PrintTo(const Example& example, std::ostream* os) { *os << example.file; }

Legs allBut(int K, int lifted) {
  Legs legs;
  for (int leg = 0; leg < K; ++leg)
    if (leg != lifted) legs.push_back(leg);
  return legs;
}

std::vector<Legs> waveCycle(int K, const Legs& order) {
  std::vector<Legs> steps;
  for (int leg : order) steps.push_back(allBut(K, leg));
  return steps;
}

std::vector<Example> examples() {
  return {
      {"hopper_hop.yaml", 1, {{}}},
      {"biped_walk.yaml", 2, {{1}, {0}}},
      {"quadruped_trot.yaml", 4, {{0, 3}, {1, 2}}},
      {"quadruped_wave.yaml", 4, waveCycle(4, {0, 3, 1, 2})},
      {"hexapod_tripod.yaml", 6, {{0, 3, 4}, {1, 2, 5}}},
      {"hexapod_wave.yaml", 6, waveCycle(6, {4, 2, 0, 5, 3, 1})},
      {"octopod_alternating.yaml", 8, {{0, 3, 4, 7}, {1, 2, 5, 6}}},
  };
}

std::string examplePath(const Example& example) { return std::string(KLEG_EXAMPLES_DIR) + "/" + example.file; }

int steps(double duration, double dt) { return static_cast<int>(std::lround(duration / dt)); }

/// The legs in contact on each interval, from the pattern's own keys in the file.
std::vector<Legs> promisedSchedule(const Example& example) {
  const ConfigNode gait = ConfigNode::loadFile(examplePath(example))["gait"];
  const ConfigNode pattern = gait["pattern"];
  const double dt = gait["dt"].asNumber();
  const int cycles = pattern.integer("cycles", 1);
  const int swing = steps(pattern["swing"].asNumber(), dt);
  const int stance = steps(pattern.number("stance", 0.0), dt);
  const int settle = steps(pattern.number("settle", 0.2), dt);
  Legs all;
  for (int leg = 0; leg < example.legs; ++leg) all.push_back(leg);

  std::vector<Legs> schedule(static_cast<std::size_t>(settle), all);
  for (int c = 0; c < cycles; ++c) {
    for (const Legs& step : example.cycle) {
      schedule.insert(schedule.end(), static_cast<std::size_t>(swing), step);
      schedule.insert(schedule.end(), static_cast<std::size_t>(stance), all);
    }
  }
  schedule.insert(schedule.end(), static_cast<std::size_t>(settle), all);
  return schedule;
}

class GeneratedGait : public ::testing::TestWithParam<Example> {};

TEST_P(GeneratedGait, PlansConvergedWithThePhysicsAndThePromisedPhases) {
  const Example& example = GetParam();
  const auto scenario = std::make_shared<Scenario>(loadScenarioFile(examplePath(example)));
  ASSERT_EQ(scenario->robot.legCount(), example.legs);
  const PlanningProblem pp = assemble(scenario);

  // The schedule the pattern promises.
  const std::vector<Legs> promised = promisedSchedule(example);
  ASSERT_EQ(pp.layout.interval_count, static_cast<int>(promised.size()));
  for (int i = 0; i < pp.layout.interval_count; ++i)
    EXPECT_EQ(pp.layout.schedule->legsInContact(i), promised[static_cast<std::size_t>(i)]) << "interval " << i;

  SolverOptions options = scenario->solver;
  options.verbose = false;
  const SolverResult result = makeSolver("ipopt")->solve(pp.problem, options);
  ASSERT_TRUE(result.converged()) << example.file << ": " << result.brief();
  EXPECT_LE(result.max_violation, kViolationTolerance);
  EXPECT_LE(pp.problem.maxViolation(result.x.data()), kViolationTolerance);
  RecordProperty("iterations", result.iterations);
  RecordProperty("solve_seconds", std::to_string(result.seconds));

  const Plan plan = extractPlan(pp, result.x);
  EXPECT_LT(resimulationError(pp, plan), kViolationTolerance);
  EXPECT_NEAR(plan.com.back().x(), scenario->task.goal.x(), kViolationTolerance);
  EXPECT_NEAR(plan.com.back().y(), scenario->task.goal.y(), kViolationTolerance);
  for (int i = 0; i < pp.layout.interval_count; ++i) {
    const Legs& down = promised[static_cast<std::size_t>(i)];
    for (int leg = 0; leg < example.legs; ++leg) {
      const bool contact = std::find(down.begin(), down.end(), leg) != down.end();
      const auto ui = static_cast<std::size_t>(i), ul = static_cast<std::size_t>(leg);
      EXPECT_EQ(plan.contact[ui][ul], contact) << "interval " << i << " leg " << leg;
      if (contact) continue;
      // A leg off the ground has no force variable and carries nothing.
      EXPECT_EQ(pp.layout.forceIndex(i, leg), -1);
      EXPECT_EQ(plan.force[ui][ul], Eigen::Vector3d::Zero()) << "interval " << i << " leg " << leg;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, GeneratedGait, ::testing::ValuesIn(examples()),
                         [](const ::testing::TestParamInfo<Example>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace kleg::test
