/// Gaps wider than a foot reaches: the terrain pass lets a leg the gait has in
/// the air pass over them, refuses a gait that keeps a leg down over one
/// (naming the leg, the gap and the air time it would need), and the plans
/// that cross keep every foot off the gap and draw each swing above its edges.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include "kleg/core/output/layout_text.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

/// A trot with long legs, reach ±0.3 m along x around hips at ±0.35 m, 2 m
/// forward over `width` of gap from x = 0.8, with 0.1 s swings.
std::string longLegTrot(double width) {
  return "robot:\n  mass: 30.0\n  nominal_height: 0.45\n  legs:\n"
         "    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.3, 0.10, 0.10]}\n"
         "    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.3, 0.10, 0.10]}\n"
         "    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.3, 0.10, 0.10]}\n"
         "    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.3, 0.10, 0.10]}\n"
         "environment: {terrain: {type: gap, x: 0.8, width: " + std::to_string(width) + "}}\n"
         "task: {start: [0.0, 0.0], goal: [2.0, 0.0]}\n"
         "gait:\n  dt: 0.02\n  pattern: {type: trot, cycles: 34, swing: 0.1, stance: 0.0, settle: 0.2}\n"
         "planner: " + plannerWith("", 0.1) + "\n";
}

TEST(TerrainPassGaps, TheWidestGapATrotCrossesIsTwiceItsReachAlongTheWalk) {
  // On paper: a trot lifts LF with RH and RF with LH, so at every knot one
  // front foot (and one hind foot) is down. Both front hips sit at x = c + 0.35
  // and reach ±b_x = ±0.3 m, so the front foot that is down has ground only
  // while the hip is within 0.3 m of an edge: the widest gap is 2·b_x = 0.6 m,
  // whatever the swing (a longer swing lifts one front foot longer, never
  // both). The cells (2.5 cm) cost up to a cell at each edge, so 0.54 m (10 %
  // narrower) leaves every reach box ground; 0.66 m (10 % wider) leaves the
  // hip 0.06 m with no ground in reach, more than it moves between two
  // contact middles (≤ 0.56 m/s × 0.1 s at the peak of the 7.2 s walk).
  const auto narrower = scenarioFrom(longLegTrot(0.54));
  const Seed seed = passSeed(*narrower);
  const Terrain& terrain = *narrower->environment.terrain;
  for (std::size_t r = 0; r < seed.footholds.size(); ++r) {
    ASSERT_TRUE(seed.footholds[r] && seed.foothold_regions[r]);
    EXPECT_TRUE(terrain.footholdAllowed(seed.footholds[r]->x(), seed.footholds[r]->y()));
    // The box the NLP keeps the foot in lies wholly on one side of the gap.
    const GroundBox& box = *seed.foothold_regions[r];
    EXPECT_TRUE(box.upper.x() < 0.8 || box.lower.x() > 0.8 + 0.54) << box.lower.x() << " " << box.upper.x();
  }
  // No timing carries the front feet over more: the one interval of a
  // hand-over adds v_max Δt (at most 3 L/T, here 0.835 m/s) to 2·b_x.
  expectInputError(longLegTrot(0.66), "the gait cannot carry LF and RF over the gap from x = 0.8 to 1.46 m, 0.66 m wide");
  expectInputError(longLegTrot(0.66), "crosses at most 2 b_x + v_max·0.02 s = 0.6 + 0.0167 = 0.617 m");
  expectInputError(longLegTrot(0.66), "the smallest change that crosses it: LF and RF in the air together for ");
}

/// The flying trot of gap_wide.yaml with the gap from x = 0.70 `width` wide.
std::string flyingTrot(double width) {
  std::string text = exampleText("gap_wide.yaml");
  const std::string gap = "terrain: {type: gap, x: 0.7, width: 0.45}";
  text.replace(text.find(gap), gap.size(), "terrain: {type: gap, x: 0.7, width: " + std::to_string(width) + "}");
  return text;
}

/// Where the terrain lets no foot stand along y = 0: the gap's two edges [m].
std::pair<double, double> gapEdges(const Terrain& terrain) {
  double near = -1.0, far = -1.0;
  for (double x = 0.0; x < 3.0; x += 1e-3) {
    if (!terrain.footholdAllowed(x, 0.0) && near < 0.0) near = x;
    if (!terrain.footholdAllowed(x, 0.0)) far = x;
  }
  return {near, far};
}

TEST(TerrainPassGaps, AFlightBetweenTheDiagonalPairsCarriesATrotOverWhatItsReachCannot) {
  // On paper: with no flight one front foot is always down, so the widest
  // gap is 2·b_x = 0.3 m; the plain trot with gap_wide's timing is refused
  // over 0.45 m, naming a front leg. With a flight of t_f between the pairs,
  // the front hips must move on by w − 2·b_x while all feet are in the air,
  // w ≤ 2·b_x + v·t_f, v the speed of the flight (the optimizer's choice).
  // The pass judges each contact by the reach box at its middle along the
  // minimum-jerk reference (2.8 s, 1.8 m): of the runs around the gap from
  // x = 0.70, RH's (1.4–1.8 s) has its hip at 0.788 m at the middle, ground
  // from 0.638 on, and LH's (2.0–2.4 s) at 1.325 m, ground up to 1.475 m.
  // So the gap may end at 1.475 m: w_max = 1.475 − 0.70 = 0.775 m (less up
  // to a 2.5 cm cell at the edge), far beyond 2·b_x. A gap of 0.70 m (10 %
  // narrower) plans: RF's last knot on the ground before it is 1.15 s, LF's
  // first after it 1.4 s, and between them the optimizer moves the hips on
  // by at least w − 2·b_x = 0.40 m. One of 0.85 m (10 % wider) is refused
  // naming LH.
  std::string plain = exampleText("gap_wide.yaml");
  for (std::size_t at; (at = plain.find("    - {type: flight, duration: 0.2}\n")) != std::string::npos;)
    plain.erase(at, std::string("    - {type: flight, duration: 0.2}\n").size());
  // The planner's search for a way round fails; it need not take long.
  const std::string limit = "time_limit: 2.0";
  plain.replace(plain.find(limit), limit.size(), "time_limit: 0.1");
  // No timing the pass searches crosses it (timing_search.h): the front legs' band.
  expectInputError(plain, "the gait cannot carry LF and RF over the gap from x = 0.7 to 1.15 m, 0.45 m wide");
  expectInputError(plain, "crosses at most 2 b_x + v_max·0.05 s = 0.3 + ");

  const Solved narrower = solve(flyingTrot(0.70));
  ASSERT_TRUE(narrower.result.converged()) << narrower.result.brief();
  const Terrain& terrain = *narrower.problem.scenario->environment.terrain;
  for (const PlannedFoothold& f : narrower.plan.footholds)
    EXPECT_TRUE(terrain.footholdAllowed(f.position.x(), f.position.y())) << "leg " << f.leg << " at " << f.position.x();
  const double dt = narrower.problem.scenario->gait.dt;
  const auto knot = [&](double t) { return static_cast<std::size_t>(std::lround(t / dt)); };
  EXPECT_GE(narrower.plan.com[knot(1.4)].x() - narrower.plan.com[knot(1.15)].x(), 0.40 - 1e-6);

  // Wider than the searched timings carry the front legs through a flight.
  expectInputError(flyingTrot(0.85), "the gait cannot carry LF and RF over the gap from x = 0.7 to 1.55 m, 0.85 m wide");
  expectInputError(flyingTrot(0.85), "the smallest change that crosses it: LF and RF in the air together for ");
}

TEST(TerrainPassGaps, TheLineSaysWhenTheStraightLineServedWithoutASearch) {
  // Over the gap of gap_wide.yaml some foot of the straight line has no
  // ground, but each leg the gait has down does: the line is the path.
  const auto wide = scenarioFrom(exampleText("gap_wide.yaml"));
  const TerrainPassSummary pass = *passSeed(*wide).terrain_pass;
  EXPECT_EQ(pass.source, BodyPathSource::straight_line);
  EXPECT_EQ(terrainPassLine(pass).rfind("terrain pass: the straight line of 1.8 m has ground for the legs down, "
                                        "no search, in ", 0),
            0u)
      << terrainPassLine(pass);
  // Over gap.yaml's narrower gap every leg finds ground: the planner's path.
  const auto narrow = scenarioFrom(exampleText("gap.yaml"));
  const TerrainPassSummary planned = *passSeed(*narrow).terrain_pass;
  EXPECT_EQ(planned.source, BodyPathSource::planner);
  EXPECT_EQ(terrainPassLine(planned).rfind("terrain pass: RRTConnect found a body path of ", 0), 0u);
}

TEST(TerrainPassGaps, WithOptimizedDurationsAGapTheWrittenTimingCannotCrossIsLeftToTheOptimizer) {
  // gap_wide's gap moved 5 cm nearer: timed with minimum jerk, RF stands
  // from 0.8 to 1.2 s with its reach wholly over the gap from 1 s on; with
  // the durations as written the pass times the body otherwise along the
  // line (timing_search.h). With the durations free the pass leaves the
  // timing to the optimizer: it gives such a run the foothold cell nearest
  // its nominal place, says so, and the optimizer finds a timing that keeps
  // every foot off the gap.
  std::string text = exampleText("gap_wide.yaml");
  const std::string gap = "x: 0.7,";
  text.replace(text.find(gap), gap.size(), "x: 0.65,");
  EXPECT_TRUE(passSeed(*scenarioFrom(text)).terrain_pass->retimed);

  const std::string gait_end = "    - {type: stance, duration: 0.2}\nplanner:";
  std::string scenario = text;
  scenario.replace(scenario.find(gait_end), gait_end.size(),
                   "    - {type: stance, duration: 0.2}\n  optimize_durations: {min: 0.05, max: 0.6}\nplanner:");
  const TerrainPassSummary pass = *passSeed(*scenarioFrom(scenario)).terrain_pass;
  EXPECT_EQ(pass.left_to_timing, 2);
  EXPECT_NE(terrainPassLine(pass).find("the written timing leaves 2 contact runs without ground in reach, left to the "
                                       "optimized durations (no foothold for leg RF, on the ground from t = 0.8 to 1.2 s)"),
            std::string::npos)
      << terrainPassLine(pass);

  const Solved s = solve(scenario);
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const Terrain& terrain = *s.problem.scenario->environment.terrain;
  for (const PlannedFoothold& f : s.plan.footholds)
    EXPECT_TRUE(terrain.footholdAllowed(f.position.x(), f.position.y())) << "leg " << f.leg << " at " << f.position.x();
}

class OverAWideGap : public ::testing::TestWithParam<const char*> {};

TEST_P(OverAWideGap, NoFootStandsInTheGapAndEverySwingClearsItsEdges) {
  const std::string text = exampleText(GetParam());
  const Solved s = solve(text);
  ASSERT_TRUE(s.result.converged()) << s.result.brief();
  const Scenario& scenario = *s.problem.scenario;
  const Terrain& terrain = *scenario.environment.terrain;
  const auto [near, far] = gapEdges(terrain);
  ASSERT_GT(far, near);
  int beyond = 0;
  for (const PlannedFoothold& f : s.plan.footholds) {
    EXPECT_TRUE(terrain.footholdAllowed(f.position.x(), f.position.y())) << "leg " << f.leg << " at " << f.position.x();
    if (f.position.x() > far) ++beyond;
  }
  EXPECT_GT(beyond, 0);
  // Each edge of the gap: where a swing foot's drawn path passes over it, it
  // is above the ground (height 0) by a good part of the swing height. A foot
  // that lifts off or lands within one interval's travel of an edge (the
  // segment from or to its foothold) passes it above the ground, not cutting it.
  int crossings = 0;
  const auto& contact = s.plan.contact;
  for (int leg = 0; leg < static_cast<int>(scenario.robot.legs.size()); ++leg) {
    const std::size_t l = static_cast<std::size_t>(leg);
    for (std::size_t i = 0; i + 1 < s.plan.foot.size(); ++i) {
      const Eigen::Vector3d a = s.plan.foot[i][l];
      const Eigen::Vector3d b = s.plan.foot[i + 1][l];
      const bool from_ground = contact[i][l] || (i > 0 && contact[i - 1][l]);  // row i is the foothold
      const bool to_ground = contact[i + 1][l];
      for (double edge : {near, far}) {
        if ((a.x() - edge) * (b.x() - edge) > 0.0 || a.x() == b.x()) continue;
        const double z = a.z() + (b.z() - a.z()) * (edge - a.x()) / (b.x() - a.x());
        EXPECT_GT(z, from_ground || to_ground ? 0.0 : 0.02) << "leg " << leg << " over the edge at x = " << edge;
        ++crossings;
      }
    }
  }
  EXPECT_GE(crossings, 8);  // four feet, two edges each
}

INSTANTIATE_TEST_SUITE_P(Examples, OverAWideGap, ::testing::Values("gap_wide.yaml", "gap_bound.yaml", "gap_flight.yaml"));

}  // namespace
}  // namespace kleg::test
