/// A generated gait is the gait its name says on the robot's nominal feet,
/// or refused (phases/pattern_geometry.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

struct Foot {
  std::string name;
  double x, y;
};

/// `pattern` on a robot with these feet, listed in this order.
std::string scenarioWith(const std::vector<Foot>& feet, const std::string& pattern) {
  std::string legs;
  for (const Foot& f : feet)
    legs += "    - {name: " + f.name + ", nominal: [" + std::to_string(f.x) + ", " + std::to_string(f.y) +
            ", -0.45], range: [0.15, 0.10, 0.10]}\n";
  return "robot:\n  mass: 30\n  nominal_height: 0.45\n  legs:\n" + legs +
         "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\ngait:\n  dt: 0.05\n  pattern: {type: " + pattern +
         ", cycles: 1, swing: 0.2}\n";
}

const Foot LF{"LF", 0.35, 0.2}, RF{"RF", 0.35, -0.2}, LH{"LH", -0.35, 0.2}, RH{"RH", -0.35, -0.2};

TEST(PatternGeometry, TheQuadrupedPatternsHoldForLegsListedAsTheyAssume) {
  for (const char* pattern : {"trot", "pace", "bound"})
    EXPECT_EQ(refusalOf(scenarioWith({LF, RF, LH, RH}, pattern)), "") << pattern;
}

TEST(PatternGeometry, RightBeforeLeftGivesTheSameGaitsAndPasses) {
  // Unitree lists FR, FL, RR, RL: the trot's, pace's and bound's pairs stay theirs.
  for (const char* pattern : {"trot", "pace", "bound"})
    EXPECT_EQ(refusalOf(scenarioWith({RF, LF, RH, LH}, pattern)), "") << pattern;
}

TEST(PatternGeometry, AFrontPairSwappedTurnsTheTrotIntoAPaceAndIsRefused) {
  const std::string text = refusalOf(scenarioWith({RF, LF, LH, RH}, "trot"));
  EXPECT_NE(text.find("gait.pattern.type: the trot puts RF, RH down together, which are not on alternate sides"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("LF, RF, LH, RH"), std::string::npos) << text;
  EXPECT_NE(refusalOf(scenarioWith({RF, LF, LH, RH}, "pace")).find("not on one side"), std::string::npos);
  EXPECT_NE(refusalOf(scenarioWith({LF, LH, RF, RH}, "bound")).find("not one pair, front or hind"), std::string::npos);
}

TEST(PatternGeometry, TheTripodOfAHexapodListedOtherwiseIsRefused) {
  const Foot L1{"L1", 0.4, 0.2}, R1{"R1", 0.4, -0.2}, L2{"L2", 0.0, 0.25}, R2{"R2", 0.0, -0.25}, L3{"L3", -0.4, 0.2},
      R3{"R3", -0.4, -0.2};
  EXPECT_EQ(refusalOf(scenarioWith({L1, R1, L2, R2, L3, R3}, "tripod")), "");
  // alternating is the index rule for any even K, whatever the layout.
  EXPECT_EQ(refusalOf(scenarioWith({L1, L2, L3, R1, R2, R3}, "alternating")), "");
  EXPECT_NE(refusalOf(scenarioWith({L1, L2, L3, R1, R2, R3}, "tripod")).find("gait.pattern.type"), std::string::npos);
}

TEST(PatternGeometry, FeetOnTheCentreLineDecideNothing) {
  const Foot F{"F", 0.35, 0.0}, H{"H", -0.35, 0.0}, L{"L", 0.0, 0.2}, R{"R", 0.0, -0.2};
  EXPECT_EQ(refusalOf(scenarioWith({F, L, R, H}, "trot")), "");
}

}  // namespace
}  // namespace kleg::test
