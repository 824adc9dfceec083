/// Generated gaits (docs/scenario.md): each pattern's phases and contact sets for
/// the K it fits, the settle and stance phases around them, and the errors
/// for a pattern that does not fit, a bad order or a duration off the grid.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kleg/phases/gait_pattern.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using Legs = std::vector<int>;

/// What a phase is, as the test compares it.
struct Expected {
  std::string type;
  Legs contact;
  double duration;  ///< [s]
};

std::vector<std::shared_ptr<const Phase>> expand(const std::string& pattern, int K) {
  const ConfigNode root = ConfigNode::loadString("pattern: " + pattern + "\n", "gait.yaml");
  return expandGaitPattern(root["pattern"], K);
}

void expectPhases(const std::vector<std::shared_ptr<const Phase>>& phases, int K,
                  const std::vector<Expected>& expected) {
  ASSERT_EQ(phases.size(), expected.size());
  for (std::size_t p = 0; p < phases.size(); ++p) {
    SCOPED_TRACE("phase " + std::to_string(p) + ": " + phases[p]->describe());
    EXPECT_EQ(phases[p]->type(), expected[p].type);
    EXPECT_EQ(phases[p]->contactLegs(K), expected[p].contact);
    EXPECT_DOUBLE_EQ(phases[p]->duration(), expected[p].duration);
  }
}

Legs all(int K) {
  Legs legs;
  for (int leg = 0; leg < K; ++leg) legs.push_back(leg);
  return legs;
}

Legs allBut(int K, int lifted) {
  Legs legs;
  for (int leg = 0; leg < K; ++leg)
    if (leg != lifted) legs.push_back(leg);
  return legs;
}

/// One cycle's steps of `swing` seconds wrapped in settle stances of 0.2 s, no stance between.
std::vector<Expected> settled(int K, std::vector<Expected> steps) {
  steps.insert(steps.begin(), {"stance", all(K), 0.2});
  steps.push_back({"stance", all(K), 0.2});
  return steps;
}

/// The contact sets of one cycle, without settle phases around it.
std::vector<Legs> cycle(const std::string& type, int K) {
  std::vector<Legs> contacts;
  for (const auto& phase : expand("{type: " + type + ", swing: 0.2, settle: 0}", K))
    contacts.push_back(phase->contactLegs(K));
  return contacts;
}

std::string errorOf(const std::string& pattern, int K) {
  try {
    expand(pattern, K);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GaitPattern, TheFixedPatternsFollowTheTable) {
  expectPhases(expand("{type: trot, swing: 0.3}", 4), 4,
               settled(4, {{"support", {0, 3}, 0.3}, {"support", {1, 2}, 0.3}}));
  expectPhases(expand("{type: pace, swing: 0.3}", 4), 4,
               settled(4, {{"support", {1, 3}, 0.3}, {"support", {0, 2}, 0.3}}));
  expectPhases(expand("{type: bound, swing: 0.3}", 4), 4,
               settled(4, {{"support", {2, 3}, 0.3}, {"support", {0, 1}, 0.3}}));
  expectPhases(expand("{type: tripod, swing: 0.3}", 6), 6,
               settled(6, {{"support", {0, 3, 4}, 0.3}, {"support", {1, 2, 5}, 0.3}}));
  expectPhases(expand("{type: walk, swing: 0.3}", 2), 2,
               settled(2, {{"swing", {1}, 0.3}, {"swing", {0}, 0.3}}));
  expectPhases(expand("{type: hop, swing: 0.1}", 1), 1, settled(1, {{"flight", {}, 0.1}}));
  expectPhases(expand("{type: pronk, swing: 0.1}", 4), 4, settled(4, {{"flight", {}, 0.1}}));
  expectPhases(expand("{type: pronk, swing: 0.1}", 1), 1, settled(1, {{"flight", {}, 0.1}}));
}

TEST(GaitPattern, WaveSwingsEachLegAloneInTurnForAnyK) {
  for (int K : {1, 2, 3, 4, 5, 6, 8}) {
    SCOPED_TRACE("K = " + std::to_string(K));
    std::vector<Expected> steps;
    for (int leg = 0; leg < K; ++leg) steps.push_back({"swing", allBut(K, leg), 0.2});
    expectPhases(expand("{type: wave, swing: 0.2}", K), K, settled(K, steps));
  }
}

TEST(GaitPattern, WaveOrderReordersTheSwings) {
  expectPhases(expand("{type: wave, swing: 0.2, order: [0, 3, 1, 2]}", 4), 4,
               settled(4, {{"swing", {1, 2, 3}, 0.2},
                           {"swing", {0, 1, 2}, 0.2},
                           {"swing", {0, 2, 3}, 0.2},
                           {"swing", {0, 1, 3}, 0.2}}));
}

TEST(GaitPattern, AlternatingIsTheTrotForFourTheTripodForSixAndPairsDownEachSideForEight) {
  EXPECT_EQ(cycle("alternating", 4), cycle("trot", 4));
  EXPECT_EQ(cycle("alternating", 6), cycle("tripod", 6));
  EXPECT_EQ(cycle("alternating", 8), (std::vector<Legs>{{0, 3, 4, 7}, {1, 2, 5, 6}}));
  EXPECT_EQ(cycle("alternating", 2), (std::vector<Legs>{{0}, {1}}));
  // The phases are support phases, as the table writes them, for every even K.
  expectPhases(expand("{type: alternating, swing: 0.2}", 8), 8,
               settled(8, {{"support", {0, 3, 4, 7}, 0.2}, {"support", {1, 2, 5, 6}, 0.2}}));
  expectPhases(expand("{type: alternating, swing: 0.2}", 2), 2,
               settled(2, {{"support", {0}, 0.2}, {"support", {1}, 0.2}}));
}

TEST(GaitPattern, EveryStepIsFollowedByItsStanceAndTheGaitIsSettledAtBothEnds) {
  const auto phases = expand("{type: trot, cycles: 2, swing: 0.3, stance: 0.1, settle: 0.4}", 4);
  expectPhases(phases, 4,
               {{"stance", all(4), 0.4},
                {"support", {0, 3}, 0.3}, {"stance", all(4), 0.1},
                {"support", {1, 2}, 0.3}, {"stance", all(4), 0.1},
                {"support", {0, 3}, 0.3}, {"stance", all(4), 0.1},
                {"support", {1, 2}, 0.3}, {"stance", all(4), 0.1},
                {"stance", all(4), 0.4}});
}

TEST(GaitPattern, SettleDefaultsToAFifthOfASecondAndZeroLeavesItOut) {
  const auto defaulted = expand("{type: hop, swing: 0.1, stance: 0.2}", 1);
  ASSERT_EQ(defaulted.size(), 4u);
  EXPECT_DOUBLE_EQ(defaulted.front()->duration(), 0.2);
  EXPECT_DOUBLE_EQ(defaulted.back()->duration(), 0.2);
  expectPhases(expand("{type: hop, cycles: 2, swing: 0.1, stance: 0.2, settle: 0}", 1), 1,
               {{"flight", {}, 0.1}, {"stance", {0}, 0.2}, {"flight", {}, 0.1}, {"stance", {0}, 0.2}});
}

TEST(GaitPattern, APatternThatDoesNotFitKNamesThePatternAndK) {
  const struct {
    const char* pattern;
    int K;
    const char* name;
  } misfits[] = {{"{type: trot, swing: 0.2}", 6, "'trot'"},
                 {"{type: walk, swing: 0.2}", 4, "'walk'"},
                 {"{type: hop, swing: 0.2}", 2, "'hop'"},
                 {"{type: alternating, swing: 0.2}", 3, "'alternating'"},
                 {"{type: tripod, swing: 0.2}", 4, "'tripod'"},
                 {"{type: bound, swing: 0.2}", 2, "'bound'"}};
  for (const auto& misfit : misfits) {
    SCOPED_TRACE(misfit.pattern);
    const std::string message = errorOf(misfit.pattern, misfit.K);
    EXPECT_NE(message.find(misfit.name), std::string::npos) << message;
    EXPECT_NE(message.find("K = " + std::to_string(misfit.K)), std::string::npos) << message;
    EXPECT_NE(message.find("gait.yaml:1"), std::string::npos) << message;
  }
}

TEST(GaitPattern, AnUnknownPatternIsAnError) {
  EXPECT_NE(errorOf("{type: gallop, swing: 0.2}", 4).find("unknown gait pattern 'gallop'"), std::string::npos);
}

TEST(GaitPattern, ABadOrderIsAnError) {
  for (const char* order : {"[0, 1, 2]", "[0, 1, 2, 2]", "[0, 1, 2, 4]", "[0, 1, 2, 3, 0]", "[]", "3"}) {
    SCOPED_TRACE(order);
    const std::string message = errorOf(std::string("{type: wave, swing: 0.2, order: ") + order + "}", 4);
    EXPECT_NE(message.find("pattern.order"), std::string::npos) << message;
  }
  const std::string not_wave = errorOf("{type: trot, swing: 0.2, order: [0, 1, 2, 3]}", 4);
  EXPECT_NE(not_wave.find("only the wave pattern takes an order"), std::string::npos) << not_wave;
}

TEST(GaitPattern, BadCountsAndDurationsAreErrors) {
  EXPECT_NE(errorOf("{type: trot, cycles: 0, swing: 0.2}", 4).find("pattern.cycles"), std::string::npos);
  EXPECT_NE(errorOf("{type: trot, swing: 0}", 4).find("pattern.swing"), std::string::npos);
  EXPECT_NE(errorOf("{type: trot}", 4).find("pattern.swing"), std::string::npos);
  EXPECT_NE(errorOf("{type: trot, swing: 0.2, stance: -0.1}", 4).find("pattern.stance"), std::string::npos);
  EXPECT_NE(errorOf("{type: trot, swing: 0.2, settle: -0.1}", 4).find("pattern.settle"), std::string::npos);
  EXPECT_NE(errorOf("{type: trot, swing: 0.2, stride: 1}", 4).find("stride"), std::string::npos);
}

TEST(GaitPattern, DurationsOffTheTimeGridAreAnErrorNamingTheirKey) {
  struct Case {
    std::string pattern, key, type;
  };
  const std::vector<Case> cases = {{"{type: trot, swing: 0.31}", "gait.pattern.swing", "trot"},
                                   {"{type: trot, swing: 0.3, stance: 0.05}", "gait.pattern.stance", "trot"},
                                   {"{type: pace, swing: 0.3, settle: 0.11}", "gait.pattern.settle", "pace"}};
  for (const auto& [pattern, key, type] : cases) {
    SCOPED_TRACE(pattern);
    std::string message;
    try {
      scenarioFrom(quadrupedScenario("  dt: 0.02\n  pattern: " + pattern + "\n"), "trot.yaml");
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("trot.yaml:"), std::string::npos) << message;
    EXPECT_NE(message.find(key + ":"), std::string::npos) << message;
    EXPECT_NE(message.find("the " + type + " pattern"), std::string::npos) << message;
    EXPECT_NE(message.find("not a whole multiple of dt"), std::string::npos) << message;
  }
}

TEST(GaitPattern, AnOffGridDefaultSettleIsAnErrorSayingSo) {
  std::string message;
  try {
    scenarioFrom(quadrupedScenario("  dt: 0.03\n  pattern: {type: trot, swing: 0.3}\n"), "trot.yaml");
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("gait.pattern:"), std::string::npos) << message;
  EXPECT_NE(message.find("default"), std::string::npos) << message;
}

}  // namespace
}  // namespace kleg::test
