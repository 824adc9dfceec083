/// The stage map the assembler gives the NLP: knot states and the forces of
/// an interval in their stage, a foothold over its contact run and the knot
/// after it, and a map that does not describe every variable refused.

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

TEST(StageMap, KnotStatesForcesAndFootholdsHaveTheirStages) {
  const PlanningProblem pp = problemFrom(smallTrot(0.1));
  const Layout& layout = pp.layout;
  const StageMap& map = pp.problem.stages();
  ASSERT_EQ(map.stage_count, layout.knot_count);
  ASSERT_EQ(map.spans.size(), static_cast<std::size_t>(pp.problem.variableCount()));
  const auto expectSpan = [&](int index, int first, int last) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(map.spans[index + a].first, first) << "variable " << index + a;
      EXPECT_EQ(map.spans[index + a].last, last) << "variable " << index + a;
    }
  };
  for (int i = 0; i < layout.knot_count; ++i) {
    expectSpan(layout.comIndex(i), i, i);
    expectSpan(layout.linMomIndex(i), i, i);
    expectSpan(layout.angMomIndex(i), i, i);
  }
  int forces = 0;
  for (int i = 0; i < layout.interval_count; ++i)
    for (int leg = 0; leg < layout.leg_count; ++leg)
      if (layout.forceIndex(i, leg) >= 0) expectSpan(layout.forceIndex(i, leg), i, i), ++forces;
  EXPECT_GT(forces, 0);
  const auto& runs = layout.schedule->runs();
  ASSERT_EQ(runs.size(), layout.foothold.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    expectSpan(layout.foothold[r], runs[r].first, runs[r].last + 1);
    EXPECT_TRUE(map.spans[layout.foothold[r]].coupling());
  }
}

TEST(StageMap, AProblemKeepsOnlyAMapOfAllItsVariablesInItsStages) {
  PlanningProblem pp = problemFrom(smallTrot(0.1));
  const int n = pp.problem.variableCount();
  EXPECT_THROW(pp.problem.setStages(StageMap::unknown(n - 1, 3)), std::invalid_argument);
  StageMap outside = StageMap::unknown(n, 3);
  outside.spans[0] = StageSpan{2, 3};
  EXPECT_THROW(pp.problem.setStages(outside), std::invalid_argument);
  pp.problem.setStages(StageMap::unknown(n, 3));
  EXPECT_EQ(pp.problem.stages().stage_count, 3);
  EXPECT_EQ(pp.problem.stages().spans[0].last, 2);
}

}  // namespace
}  // namespace kleg::test
