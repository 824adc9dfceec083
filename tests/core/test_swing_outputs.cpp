/// What the outputs say of the swing feet: solution.json's `swing` (each
/// foot in the air at each knot, null in contact), trajectory.csv's feet
/// (the same points), and the swing check of summary.txt (the farthest
/// beyond a reach box, the lowest above the terrain), drawn and optimized.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/output/solution_writer.h"
#include "kleg/phases/scenario_loader.h"
#include "support/csv_table.h"
#include "support/solver_fixtures.h"
#include "support/small_swing_gait.h"
#include "support/swing_line.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using nlohmann::json;

struct Solved {
  PlanningProblem problem;
  SolverResult result;
  Plan plan;
};

Solved solved(PlanningProblem pp) {
  SolverResult result = solveQuietly(pp, pp.scenario->solver.name);
  Plan plan = extractPlan(pp, result.x);
  return {std::move(pp), std::move(result), std::move(plan)};
}

Solved solveExample(const std::string& name, const std::vector<std::string>& overrides) {
  return solved(
      assemble(std::make_shared<Scenario>(loadScenarioFile(std::string(KLEG_EXAMPLES_DIR) + "/" + name, overrides))));
}

/// The stairs with optimized swings, their reach 2 cm deeper, as
/// tests/core/test_optimized_swings.cpp solves them.
std::vector<std::string> optimizedStairs() {
  std::vector<std::string> overrides{"robot.swing=optimized"};
  for (int leg = 0; leg < 4; ++leg) overrides.push_back("robot.legs." + std::to_string(leg) + ".range=[0.15, 0.10, 0.12]");
  return overrides;
}

json solutionOf(const Solved& s) { return json::parse(solutionJson(s.problem, s.plan, s.result, 0.0)); }

/// The small gait of support/small_swing_gait.h, solved.
Solved smallGait(const std::string& swing) { return solved(problemFrom(smallSwingGait(swing))); }

Eigen::Vector3d vectorOf(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

/// `swing` has N + 1 rows of K; null exactly where the leg is in contact
/// (knot N: on the last interval); elsewhere the foot of `foot`.
void expectSwingIsTheAirFeet(const Solved& s) {
  const json j = solutionOf(s);
  const std::size_t N = s.plan.contact.size(), K = s.plan.final_foot.size();
  ASSERT_EQ(j["swing"].size(), N + 1);
  for (std::size_t i = 0; i <= N; ++i) {
    ASSERT_EQ(j["swing"][i].size(), K) << "knot " << i;
    for (std::size_t leg = 0; leg < K; ++leg) {
      const json& p = j["swing"][i][leg];
      const bool down = s.plan.contact[std::min(i, N - 1)][leg];
      EXPECT_EQ(p.is_null(), down) << "knot " << i << " leg " << leg;
      if (!down && i < N) {
        EXPECT_EQ(p, j["foot"][i][leg]) << "knot " << i << " leg " << leg;
      }
    }
  }
}

TEST(SwingOutputs, SwingHoldsEachFootInTheAirAtEveryKnotAndNullInContact) {
  const Solved optimized = smallGait("optimized");
  ASSERT_TRUE(optimized.result.converged()) << optimized.result.brief();
  expectSwingIsTheAirFeet(optimized);
  // Where P is a variable, swing is P, knot N included (RF's free last end).
  const Layout& L = optimized.problem.layout;
  const json swing = solutionOf(optimized)["swing"];
  int variables = 0;
  for (int i = 0; i < L.knot_count; ++i)
    for (int leg = 0; leg < L.leg_count; ++leg)
      if (L.swingIndex(i, leg) >= 0) {
        ++variables;
        EXPECT_EQ(vectorOf(swing[static_cast<std::size_t>(i)][static_cast<std::size_t>(leg)]),
                  optimized.result.x.segment<3>(L.swingIndex(i, leg)))
            << "knot " << i << " leg " << leg;
      }
  EXPECT_GT(variables, 0);
  ASSERT_GE(L.swingIndex(L.interval_count, 1), 0) << "RF's P_N is a variable, checked above";

  const Solved drawn = smallGait("drawn");
  ASSERT_TRUE(drawn.result.converged()) << drawn.result.brief();
  expectSwingIsTheAirFeet(drawn);
  // Drawn, RF stays at the foothold it lifts off from after its last contact.
  EXPECT_EQ(vectorOf(solutionOf(drawn)["swing"].back()[1]), drawn.plan.foot.back()[1]);
}

TEST(SwingOutputs, OnTheStairsTheCsvAirFeetAreTheSwingOfSolutionJson) {
  const Solved s = solveExample("stairs.yaml", optimizedStairs());
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const json swing = solutionOf(s)["swing"];
  const CsvTable csv = parseCsv(trajectoryCsv(s.problem, s.plan));
  ASSERT_EQ(csv.rows.size(), swing.size());
  const auto& legs = s.problem.scenario->robot.legs;
  int air = 0;
  for (std::size_t i = 0; i < swing.size(); ++i)
    for (std::size_t leg = 0; leg < legs.size(); ++leg) {
      if (swing[i][leg].is_null()) continue;
      ++air;
      for (int a = 0; a < 3; ++a) {
        const std::string name = legs[leg].name + "_foot_" + "xyz"[a] + " [m]";
        const int c = csv.column(name);
        ASSERT_GE(c, 0) << name;
        const double want = swing[i][leg][static_cast<std::size_t>(a)].get<double>();
        EXPECT_NEAR(csv.rows[i][static_cast<std::size_t>(c)], want, 1e-9 * std::max(1.0, std::abs(want))) << name << " knot " << i;
      }
    }
  EXPECT_GT(air, 8 * 2 * 2 * 4);  // at least the knots inside every swing, with lift-offs besides
}

std::string summaryOf(const Solved& s) { return summaryText(s.problem, s.plan, s.result, 0.0, 0.0); }

TEST(SwingOutputs, OverTheWideGapOptimizedSwingsStayInTheirBoxesAboveTheGround) {
  const Solved s = solveExample("gap_wide.yaml", {"robot.swing=optimized"});
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const SwingCheck check = checkSwings(s.problem, s.plan);
  int variables = 0;
  for (int i = 0; i < s.problem.layout.knot_count; ++i)
    for (int leg = 0; leg < s.problem.layout.leg_count; ++leg) variables += s.problem.layout.swingIndex(i, leg) >= 0;
  EXPECT_EQ(check.knots, variables);
  EXPECT_LE(check.reach.value, 1e-6);
  EXPECT_GE(check.clearance.value, 0.0);  // above the terrain itself, not h̄
  const std::string summary = summaryOf(s);
  EXPECT_NE(summary.find(swingCheckLine(s.problem, check)), std::string::npos) << summary;
  const std::optional<SwingLineFigures> figures = swingLineFigures(summary);
  ASSERT_TRUE(figures) << summary;
  EXPECT_LE(figures->reach, 1e-6);
  EXPECT_GE(figures->clearance, 0.0);
}

TEST(SwingOutputs, OverTheWideGapDrawnArcsAreInsideTheirBoxesAboveTheGround) {
  const Solved s = solveExample("gap_wide.yaml", {});
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const SwingCheck check = checkSwings(s.problem, s.plan);
  EXPECT_GT(check.knots, 0);
  EXPECT_LE(check.reach.value, 1e-9);
  EXPECT_GE(check.clearance.value, 0.0);
  // The summary says it as a margin inside the box, to 3 significant digits.
  const std::string summary = summaryOf(s);
  EXPECT_NE(summary.find("knots: inside the reach box by at least "), std::string::npos) << summary;
  const std::optional<SwingLineFigures> figures = swingLineFigures(summary);
  ASSERT_TRUE(figures) << summary;
  EXPECT_NEAR(figures->reach, check.reach.value, 1e-9 + 1e-3 * std::abs(check.reach.value));  // to the nanometre
  EXPECT_NEAR(figures->clearance, check.clearance.value, 1e-3 * check.clearance.value);
}

TEST(SwingOutputs, DrawnOnTheStairsTheReachFigureIsTheExcursionLines) {
  const Solved s = solveExample("stairs.yaml", {});
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const SwingCheck check = checkSwings(s.problem, s.plan);
  const SwingExcursion arcs = worstSwingExcursion(s.problem, s.plan);
  ASSERT_GE(arcs.leg, 0) << "the stairs' arcs leave their boxes (tests/core/test_drawn_swings.cpp)";
  EXPECT_EQ(check.reach.value, arcs.distance);
  EXPECT_EQ(check.reach.leg, arcs.leg);
  EXPECT_EQ(check.reach.time, arcs.time);
  const std::string summary = summaryOf(s);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(summary, m, std::regex(R"(drawn swing arcs: leave their reach boxes by up to (\S+) m)")))
      << summary;
  EXPECT_NE(summary.find("knots: up to "), std::string::npos) << summary;
  const std::optional<SwingLineFigures> figures = swingLineFigures(summary);
  ASSERT_TRUE(figures) << summary;
  EXPECT_NEAR(figures->reach, std::stod(m[1]), 5e-4);  // printed to 3 significant digits and to the millimetre
  EXPECT_GE(figures->clearance, 0.0);
}

TEST(SwingOutputs, TheObjectiveLineOfTheSummaryNamesTheSwingTerm) {
  const Solved optimized = smallGait("optimized");
  ASSERT_GT(optimized.plan.objective_terms.at("swing"), 0.0);
  char line[64];
  std::snprintf(line, sizeof line, "  + swing %.6g\n", optimized.plan.objective_terms.at("swing"));
  EXPECT_NE(summaryOf(optimized).find(line), std::string::npos) << summaryOf(optimized);
  EXPECT_EQ(summaryOf(smallGait("drawn")).find("+ swing"), std::string::npos);
}

}  // namespace
}  // namespace kleg::test
