/// A misspelt name gets the one it most likely meant (core/input/did_you_mean.h).
#include <gtest/gtest.h>

#include <string>

#include "kleg/core/input/did_you_mean.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

TEST(DidYouMean, EditsCountInsertDeleteReplaceAndANeighbourSwap) {
  EXPECT_EQ(editDistance("mass", "mass"), 0);
  EXPECT_EQ(editDistance("mss", "mass"), 1);
  EXPECT_EQ(editDistance("masss", "mass"), 1);
  EXPECT_EQ(editDistance("mast", "mass"), 1);
  EXPECT_EQ(editDistance("nominal_heigth", "nominal_height"), 1);
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

TEST(DidYouMean, TheNearestWithinTwoEditsOrNone) {
  const std::vector<std::string> keys{"mass", "nominal_height", "max_normal_force", "legs"};
  EXPECT_EQ(nearestName("nominal_heigth", keys), "nominal_height");
  EXPECT_EQ(nearestName("mas", keys), "mass");
  EXPECT_EQ(nearestName("inertia", keys), "");  // nothing near
  EXPECT_EQ(nearestName("le", keys), "");       // too short to guess from
}

TEST(DidYouMean, AnUnknownKeyAndAnUnknownPatternSayWhatWasMeant) {
  std::string robot = quadrupedRobot();
  robot.replace(robot.find("nominal_height"), 14, "nominal_heigth");
  EXPECT_NE(refusalOf(robot + "task: {start: [0, 0], goal: [0.3, 0]}\ngait: {dt: 0.1, phases: [{type: stance, "
                            "duration: 0.2}]}\n")
                .find("robot.nominal_heigth: unknown key, did you mean nominal_height? (expected one of:"),
            std::string::npos);
  EXPECT_NE(refusalOf(quadrupedScenario("  dt: 0.05\n  pattern: {type: trott, swing: 0.2}\n"))
                .find("unknown gait pattern 'trott', did you mean trot?"),
            std::string::npos);
}

}  // namespace
}  // namespace kleg::test
