/// With the terrain pass off the CoM reference stays at the start's height,
/// so only level ground is planned without it (core/scenario/scenario.cpp):
/// every terrain that rises or falls is refused at environment.terrain,
/// saying to turn the pass on; flat ground at any height is not.
#include <gtest/gtest.h>

#include <string>

#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

std::string smallTrotOn(const std::string& terrain, const std::string& planner = "") {
  return quadrupedScenario(smallTrotGait(), "[0.3, 0.0]", "environment: {terrain: " + terrain + "}\n" + planner);
}

TEST(TerrainPassOffCheck, GroundThatRisesOrFallsNeedsThePass) {
  for (const std::string terrain :
       {"{type: step, x: 0.15, height: 0.05}", "{type: stairs, x: 0.15, rise: 0.05, run: 0.3, steps: 2}",
        "{type: slope, x: 0.1, grade: 0.1}", "{type: slope, x: 5.0, grade: -0.1}",
        "{type: rough, amplitude: 0.02, wavelength: 0.6, seed: 1}"}) {
    SCOPED_TRACE(terrain);
    const std::string type = terrain.substr(7, terrain.find(',') - 7);
    EXPECT_EQ(refusalOf(smallTrotOn(terrain)).find(
                  "test.yaml:17: environment.terrain: a " + type +
                  " terrain lifts the body's reference off the start's height only through the terrain pass, which "
                  "is off: set planner.enabled: true, or plan on level ground"),
              0u)
        << refusalOf(smallTrotOn(terrain));
    EXPECT_EQ(refusalOf(smallTrotOn(terrain, "planner: {enabled: false}\n")).find("environment.terrain"), 14u);
    EXPECT_EQ(refusalOf(smallTrotOn(terrain, "planner: {enabled: true}\n")), "");
  }
}

TEST(TerrainPassOffCheck, FlatGroundAtAnyHeightIsPlannedWithoutThePass) {
  EXPECT_EQ(refusalOf(smallTrotOn("{type: flat}")), "");
  const auto raised = scenarioFrom(smallTrotOn("{type: flat, height: 0.2}"));
  EXPECT_DOUBLE_EQ(raised->startCom().z(), 0.65);
  EXPECT_EQ(refusalOf(smallTrotOn("{type: step, x: 0.15, height: 0.0}")).find("environment.terrain"), 14u)
      << "a step is judged by its type, not its height";
}

}  // namespace
}  // namespace kleg::test
