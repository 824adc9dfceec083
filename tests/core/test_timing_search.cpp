/// The terrain pass chooses the body's timing along its path (docs/model.md,
/// References): a flying trot crosses a gap wherever it lies, the minimum-jerk timing
/// stays where it serves, and a gap no timing crosses is refused before any
/// solve, with the bound of the discrete model.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kleg/core/model/rotation.h"
#include "kleg/core/output/layout_text.h"
#include "kleg/core/scenario/gap_check.h"
#include "kleg/core/terrain_pass/timed_path.h"
#include "support/terrain_pass_fixtures.h"

namespace kleg::test {
namespace {

/// examples/gap_flying_trot.yaml with its 0.5 m gap from x = `at`.
std::string flyingTrotOverGapAt(double at) {
  std::string text = exampleText("gap_flying_trot.yaml");
  const std::string gap = "terrain: {type: gap, x: 0.7, width: 0.5}";
  text.replace(text.find(gap), gap.size(), "terrain: {type: gap, x: " + std::to_string(at) + ", width: 0.5}");
  return text;
}

/// Whether some point of the leg's reach box beside c_ref(t) lies on ground a foot may stand on.
bool groundInReach(const Scenario& s, const ReferencePath& path, int leg, double t) {
  const Leg& l = s.robot.legs[static_cast<std::size_t>(leg)];
  const Eigen::Matrix2d R = yawRotation(path.yaw(t)).topLeftCorner<2, 2>();
  const Eigen::Vector2d hip = path.position(t).head<2>() + R * l.nominal.head<2>();
  for (double u = -1.0; u <= 1.0; u += 0.05)
    for (double v = -1.0; v <= 1.0; v += 0.25) {
      const Eigen::Vector2d p = hip + R * Eigen::Vector2d(u * l.range.x(), v * l.range.y());
      if (s.environment.terrain->footholdAllowed(p.x(), p.y())) return true;
    }
  return false;
}

TEST(TimingSearch, AFlyingTrotCrossesAHalfMetreGapWhereverItLies) {
  // Supports 0.3 s, flights 0.24 s, three cycles, 2.2 m, reach ±0.15 m. Timed
  // with minimum jerk the gap must lie where a flight falls (x = 0.9 to
  // 1.05); the searched timing crosses it from x = 0.60 to 1.10.
  int retimed = 0;
  for (int step = 0; step <= 10; ++step) {
    const double at = 0.60 + 0.05 * step;
    SCOPED_TRACE("gap from x = " + std::to_string(at));
    const PlanningProblem pp = problemFrom(flyingTrotOverGapAt(at));
    const Scenario& s = *pp.scenario;
    ASSERT_FALSE(s.gait.optimizesDurations());
    const SolverResult result = solveQuietly(pp, "kleg-ipm");
    ASSERT_TRUE(result.converged()) << result.brief();
    const Plan plan = extractPlan(pp, result.x);
    for (const double h : plan.step) EXPECT_DOUBLE_EQ(h, s.gait.dt);  // the durations as written
    for (const PlannedFoothold& f : plan.footholds)
      EXPECT_TRUE(s.environment.terrain->footholdAllowed(f.position.x(), f.position.y()))
          << "leg " << f.leg << " at x = " << f.position.x();
    // Each of the 182 dynamics rows holds to the tolerance (1e-6); forward
    // integration adds their misses up, far below a physical error (a
    // tampered force shows at 5e-4).
    EXPECT_LT(resimulationError(pp, plan), 182 * 1e-6);

    const Seed seed = passSeed(s);
    const auto& path = dynamic_cast<const TimedPath&>(*seed.path);
    if (!seed.terrain_pass->retimed) continue;
    ++retimed;
    // At rest at both ends, |s̈| ≤ μ g0, and ground in reach at every knot of every run.
    const BodyTiming& timing = path.timing();
    const double T = s.gait.duration();
    EXPECT_DOUBLE_EQ(timing.progress(0.0), 0.0);
    EXPECT_NEAR(timing.progress(T), path.length(), 1e-12);
    EXPECT_NEAR(timing.rate(0.0), 0.0, 1e-12);
    EXPECT_NEAR(timing.rate(T), 0.0, 1e-9);
    EXPECT_LE(timing.largestAcceleration(), s.environment.friction * s.environment.gravity + 1e-9);
    const ContactSchedule schedule = scheduleOf(s);
    for (const ContactRun& run : schedule.runs())
      for (int i = run.first; i <= run.last; ++i)
        EXPECT_TRUE(groundInReach(s, path, run.leg, i * s.gait.dt)) << "leg " << run.leg << " at knot " << i;
    // The reference follows the timing: c_ref moves at σ̇ along the straight line.
    for (int i = 0; i <= s.gait.intervalCount(); ++i)
      EXPECT_NEAR(path.velocity(i * s.gait.dt).x(), timing.rate(i * s.gait.dt), 1e-9);
  }
  EXPECT_GE(retimed, 6);  // 0.60 … 0.85 and 1.10 need another timing than minimum jerk
}

TEST(TimingSearch, TheMinimumJerkTimingStaysWhereItServes) {
  for (const char* example : {"gap_wide.yaml", "gap_flight.yaml", "gap_bound.yaml", "gap.yaml"}) {
    SCOPED_TRACE(example);
    const Seed seed = passSeed(*scenarioFrom(exampleText(example)));
    EXPECT_FALSE(seed.terrain_pass->retimed);
    EXPECT_TRUE(dynamic_cast<const TimedPath&>(*seed.path).timing().isMinimumJerk());
  }
  const Seed served = passSeed(*scenarioFrom(flyingTrotOverGapAt(0.95)));
  EXPECT_FALSE(served.terrain_pass->retimed);
  const Seed searched = passSeed(*scenarioFrom(flyingTrotOverGapAt(0.70)));
  EXPECT_TRUE(searched.terrain_pass->retimed);
  EXPECT_NE(terrainPassLine(*searched.terrain_pass).find("timed for ground in reach at every knot, at most "),
            std::string::npos);
}

/// gap_wide's trot without flights at dt 0.02: supports of 0.3 s, four cycles,
/// over a gap from x = 0.7 `width` wide.
std::string plainTrot(double width) {
  std::string text = exampleText("gap_wide.yaml");
  const std::string gap = "terrain: {type: gap, x: 0.7, width: 0.45}";
  text.replace(text.find(gap), gap.size(), "terrain: {type: gap, x: 0.7, width: " + std::to_string(width) + "}");
  const std::size_t from = text.find("  dt: 0.05"), to = text.find("planner:");
  text.replace(from, to - from, "  dt: 0.02\n  pattern: {type: trot, cycles: 4, swing: 0.3, stance: 0.0, settle: 0.2}\n");
  return text;
}

TEST(TimingSearch, APlainTrotOverMoreThanTwiceItsReachIsRefusedWithTheBound) {
  // A front foot is always down, so the CoM jumps the front legs' band only
  // from one knot to the next: w ≤ 2 b_x + v_max Δt = 0.3 + 3.52 · 0.02 m,
  // v_max = √(μ g0 D) over the 1.8 m walk.
  const std::string refusal = refusalOf(plainTrot(0.40));
  for (const char* words : {"environment.terrain: the gait cannot carry LF and RF over the gap from x = 0.7 to 1.1 m, "
                            "0.4 m wide", "at most 0.02 s apart (one interval)",
                            "crosses at most 2 b_x + v_max·0.02 s = 0.3 + 0.0703 = 0.37 m, v_max = 3.52 m/s",
                            "the smallest change that crosses it: LF and RF in the air together for 0.04 s"})
    EXPECT_NE(refusal.find(words), std::string::npos) << refusal;
  // 0.36 m is within the bound: not refused before the solve.
  const auto within = scenarioFrom(plainTrot(0.36));
  EXPECT_FALSE(gapVerdict(*within, scheduleOf(*within)).has_value());
}

TEST(TimingSearch, FlightsWidenTheBoundByWhatTheBodyTravelsInThem) {
  // The flying trot's front legs leave the band free for a flight and one
  // interval, 0.26 s: at the search's 1.81 m/s, 0.3 + 1.81 · 0.26 = 0.77 m.
  std::string wide = flyingTrotOverGapAt(0.7);
  const std::string gap = "width: 0.5}";
  wide.replace(wide.find(gap), gap.size(), "width: 0.8}");
  const auto s = scenarioFrom(wide);
  const std::optional<GapVerdict> verdict = gapVerdict(*s, scheduleOf(*s), 3.0 * 2.2 / s->gait.duration());
  ASSERT_TRUE(verdict.has_value());
  EXPECT_NEAR(verdict->air, 0.26, 1e-12);
  EXPECT_NEAR(verdict->reach, 0.3, 1e-6);
  EXPECT_NEAR(verdict->crossable, verdict->reach + verdict->speed * 0.26, 1e-12);
  EXPECT_LT(verdict->crossable, 0.8);
  EXPECT_FALSE(gapVerdict(*s, scheduleOf(*s)).has_value());  // at v_max = √(μ g0 D) it would cross
  expectInputError(wide, "the gait cannot carry LF and RF over the gap from x = 0.7 to 1.5 m, 0.8 m wide");
}

}  // namespace
}  // namespace kleg::test
