/// Receding-horizon replanning (replan/): the plant integrates eqs
/// (1)–(2) exactly where they are polynomial and applies a push over its own
/// time window, the closed loop without a push follows the open-loop plan,
/// warm-started windows take fewer iterations than cold ones, a window
/// prepared before the loop solves as one assembled in its tick, a push the
/// planner is not told of is rejected, and a horizon, rate, window start,
/// state, stance foot or index out of its range is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "kleg/core/input/error.h"
#include "kleg/replan/closed_loop.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

using Eigen::Vector3d;

/// A 1.6 s trot over 0.6 m at dt 0.02, with `extra` top-level keys.
std::string trot(const std::string& extra = "") {
  return quadrupedScenario(threeCycleTrotGait(), "[0.6, 0.0]", extra);
}

SolverOptions quiet(const Scenario& s) {
  SolverOptions options = s.solver;
  options.verbose = false;
  return options;
}

ClosedLoopSettings settings(bool warm) {
  ClosedLoopSettings loop;
  loop.replan.horizon = 0.6;
  loop.replan.warm_start = warm;
  loop.deadline = 1e9;  // time is the benchmark's business
  return loop;
}

TEST(Plant, FallsAndSpinsAsTheEquationsSay) {
  const auto s = scenarioFrom(trot());
  const Plant plant(*s);
  BodyState start;
  start.com = Vector3d(0.0, 0.0, 1.0);
  start.lin_mom = Vector3d(30.0, 0.0, 0.0);  // 1 m/s for 30 kg
  start.ang_mom = Vector3d(0.0, 0.0, 2.0);
  PlantInput none;
  none.contact.assign(4, false);
  none.force.assign(4, Vector3d::Zero());
  none.foothold.assign(4, Vector3d::Zero());
  const BodyState later = plant.advance(start, none, 0.3);
  EXPECT_NEAR(later.com.x(), 0.3, 1e-12);
  EXPECT_NEAR(later.com.z(), 1.0 - 0.5 * 9.81 * 0.09, 1e-12);
  EXPECT_NEAR(later.lin_mom.z(), -30.0 * 9.81 * 0.3, 1e-9);
  EXPECT_EQ(later.ang_mom, start.ang_mom);
  // One foot 0.1 m ahead pushing up m g: no fall, a torque −0.1 m g about y.
  PlantInput foot = none;
  foot.contact[0] = true;
  foot.force[0] = Vector3d(0.0, 0.0, 30.0 * 9.81);
  foot.foothold[0] = Vector3d(0.1, 0.0, 0.0);
  BodyState still;
  still.com = Vector3d(0.0, 0.0, 0.45);
  const BodyState held = plant.advance(still, foot, 0.2);
  EXPECT_NEAR((held.com - still.com).norm(), 0.0, 1e-12);
  EXPECT_NEAR(held.ang_mom.y(), -0.1 * 30.0 * 9.81 * 0.2, 1e-9);
}

PlantInput noFeet() {
  PlantInput none;
  none.contact.assign(4, false);
  none.force.assign(4, Vector3d::Zero());
  none.foothold.assign(4, Vector3d::Zero());
  return none;
}

TEST(Plant, AppliesAPushOverItsExactWindowWhereverItFalls) {
  const auto s = scenarioFrom(trot());
  const Plant plant(*s);
  BodyState start;
  start.com = Vector3d(0.0, 0.0, 1.0);
  const Vector3d F(0.0, 60.0, 0.0);
  // From 0.4 s over one 0.02 s tick: the pushes start and end inside 1 ms
  // steps, one within a single step.
  for (const auto& [begin, length] : {std::pair{0.4023, 0.0061}, std::pair{0.4003, 0.0004}}) {
    SCOPED_TRACE(begin);
    const ExternalPush push{F, begin, length};
    const BodyState free = plant.advance(start, noFeet(), 0.4, 0.02, {});
    const BodyState pushed = plant.advance(start, noFeet(), 0.4, 0.02, {push});
    // Δl = F·duration; Δc = F·duration/m times the time left after its middle.
    EXPECT_NEAR((pushed.lin_mom - free.lin_mom - F * length).norm(), 0.0, 1e-12);
    const Vector3d dc = F * length / 30.0 * (0.42 - (begin + length / 2));
    EXPECT_NEAR((pushed.com - free.com - dc).norm(), 0.0, 1e-12);
  }
  // A push outside the span does nothing to it.
  const BodyState later = plant.advance(start, noFeet(), 0.4, 0.02, {ExternalPush{F, 0.42, 0.1}});
  EXPECT_NEAR((later.lin_mom - plant.advance(start, noFeet(), 0.4, 0.02, {}).lin_mom).norm(), 0.0, 1e-12);
  EXPECT_NEAR((meanForce({ExternalPush{F, 0.405, 0.01}}, 0.4, 0.42) - F / 2).norm(), 0.0, 1e-12);
}

TEST(Replanning, APushBetweenTwoTicksIsAcceptedAndActs) {
  // 6 ms from 0.402 s: no tick's start (0.40, 0.42) and no midpoint (0.41).
  const auto pushed = scenarioFrom(trot("simulation:\n  pushes: {force: [0, 60, 0], start: 0.402, duration: 0.006}\n"));
  const auto free = scenarioFrom(trot());
  const ClosedLoopRun with = runClosedLoop(pushed, quiet(*pushed), settings(true));
  const ClosedLoopRun without = runClosedLoop(free, quiet(*free), settings(true));
  ASSERT_GT(with.ticks.size(), 21u);
  // The same state up to the tick that holds the push, then the momentum of its impulse.
  EXPECT_EQ(with.ticks[20].state.lin_mom, without.ticks[20].state.lin_mom);
  const Vector3d dl = with.ticks[21].state.lin_mom - without.ticks[21].state.lin_mom;
  EXPECT_NEAR((dl - Vector3d(0.0, 60.0 * 0.006, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((with.ticks[20].push - Vector3d(0.0, 60.0 * 0.006 / 0.02, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(with.ticks[19].push, Vector3d::Zero());
  EXPECT_GT((with.open_loop.back().com - without.open_loop.back().com).norm(), 1e-4);
}

TEST(Replanning, APushIsRefusedOnlyWhenItLiesWhollyOutsideThePlan) {
  const auto pushes = [](const std::string& list) { return trot("simulation:\n  pushes: " + list + "\n"); };
  // The plan is [0, 1.6 s]: a push that overlaps it by any time acts.
  EXPECT_NO_THROW(scenarioFrom(pushes("[{force: [0, 60, 0], start: 1.599, duration: 1.0}, "
                                      "{force: [0, 60, 0], start: -1.0, duration: 1.001}]")));
  EXPECT_THROW(scenarioFrom(pushes("{force: [0, 60, 0], start: 1.6, duration: 0.1}")), InputError);
  EXPECT_THROW(scenarioFrom(pushes("{force: [0, 60, 0], start: -1.0, duration: 1.0}")), InputError);
}

TEST(Replanning, AHorizonOutsideOneIntervalToThePlanIsRefused) {
  const auto s = scenarioFrom(trot());  // 1.6 s at dt 0.02
  for (double horizon : {std::numeric_limits<double>::infinity(), std::nan(""), 1e10, 1.61, 1e-6, 0.019, 0.0, -0.6}) {
    SCOPED_TRACE(horizon);
    EXPECT_NE(horizonFault(*s, horizon), "");
    ReplanSettings replan;
    replan.horizon = horizon;
    EXPECT_THROW(Replanner(s, replan, quiet(*s)), std::invalid_argument);
  }
  EXPECT_NE(horizonFault(*s, 1e10).find("at most the plan's length, T - t_0 = 1.6 s"), std::string::npos);
  EXPECT_NE(horizonFault(*s, 1e-6).find("at least one interval, gait.dt = 0.02 s"), std::string::npos);
  const std::pair<double, int> windows[] = {{0.02, 1}, {0.6, 30}, {0.65, 32}, {1.6, 80}};
  for (const auto& [horizon, intervals] : windows) {
    EXPECT_EQ(horizonFault(*s, horizon), "") << horizon;
    ReplanSettings replan;
    replan.horizon = horizon;
    EXPECT_EQ(Replanner(s, replan, quiet(*s)).windowIntervals(), intervals) << horizon;
  }
  // Left out: 0.6 s, or the whole plan when it is shorter.
  EXPECT_EQ(Replanner(s, {}, quiet(*s)).windowIntervals(), 30);
  const auto short_plan = scenarioFrom(smallTrot());  // 1 s at dt 0.05
  EXPECT_EQ(horizonOf(*short_plan, {}), 0.6);
  const auto shorter = scenarioFrom(standingStill(0.4));
  EXPECT_NEAR(horizonOf(*shorter, {}), 0.4, 1e-12);
}

TEST(Replanning, ARateWhoseTickIsNoWholeNumberOfIntervalsInThePlanIsRefused) {
  const auto s = scenarioFrom(trot());  // 1.6 s at dt 0.02
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (double rate : {0.0, -50.0, nan, inf, 0.25, 0.5, 30.0, 100.0, 1e300, 1e-300}) {
    SCOPED_TRACE(rate);
    EXPECT_NE(rateFault(*s, rate), "");
  }
  EXPECT_NE(rateFault(*s, 0.25).find("a tick (1/rate = 4 s) must be at most the plan's length"), std::string::npos);
  EXPECT_NE(rateFault(*s, 100.0).find("at least one interval"), std::string::npos);
  EXPECT_NE(rateFault(*s, 30.0).find("whole number of gait.dt"), std::string::npos);
  const std::pair<double, int> ticks[] = {{50.0, 1}, {25.0, 2}, {10.0, 5}, {0.625, 80}};
  for (const auto& [rate, intervals] : ticks) {
    EXPECT_EQ(rateFault(*s, rate), "") << rate;
    EXPECT_EQ(tickIntervalsOf(*s, rate), intervals) << rate;
  }
  for (int tick : {0, -1, 81}) {
    ClosedLoopSettings loop = settings(true);
    loop.tick_intervals = tick;
    EXPECT_THROW(runClosedLoop(s, quiet(*s), loop), std::invalid_argument) << tick;
  }
}

/// The message of what `call` throws as E, or "" when it throws nothing.
template <class E, class F>
std::string thrown(F call) {
  try {
    call();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

TEST(Replanning, TheClosedLoopRefusesSettingsItCannotRunNamingThem) {
  const auto s = scenarioFrom(trot());  // 80 intervals of 0.02 s
  const auto refusal = [&](const std::function<void(ClosedLoopSettings&)>& change) {
    ClosedLoopSettings loop = settings(true);
    change(loop);
    return thrown<std::invalid_argument>([&] { checkClosedLoop(*s, loop); });
  };
  EXPECT_EQ(refusal([](ClosedLoopSettings&) {}), "");
  EXPECT_EQ(refusal([](ClosedLoopSettings& l) { l.plant_step = 0.0; }),
            "plant_step 0: must be a finite number of seconds above 0");
  EXPECT_NE(refusal([](ClosedLoopSettings& l) { l.plant_step = std::nan(""); }).find("plant_step nan: "),
            std::string::npos);
  EXPECT_EQ(refusal([](ClosedLoopSettings& l) { l.deadline = -1.0; }),
            "deadline -1: must be a finite number of seconds, at least 0 (0: the tick)");
  EXPECT_EQ(refusal([](ClosedLoopSettings& l) { l.tick_intervals = 81; }),
            "tick_intervals 81: a tick must be 1..80 intervals, within the plan");
  EXPECT_NE(refusal([](ClosedLoopSettings& l) { l.replan.horizon = 10.0; }).find("horizon 10: "), std::string::npos);
  auto planned = std::make_shared<Scenario>(*s);
  planned->planner.enabled = true;
  EXPECT_EQ(thrown<std::invalid_argument>([&] { runClosedLoop(planned, quiet(*s), settings(true)); }),
            "planner.enabled: the closed loop replans without the terrain pass");
}

TEST(Replanning, ASolveRefusesAStartStateOrStanceFootOutOfRange) {
  const auto s = scenarioFrom(trot());  // 80 intervals; on interval 10 LF and RH are down
  Replanner replanner(s, {}, quiet(*s));
  BodyState state;
  state.com = Vector3d(0.0, 0.0, 0.45);
  const std::map<int, Vector3d> none;
  const auto solve = [&](int first, const BodyState& b, const std::map<int, Vector3d>& feet) {
    return [&, first, b, feet] { replanner.solve(first, b, feet); };
  };
  EXPECT_EQ(thrown<std::out_of_range>(solve(-1, state, none)),
            "first -1: the window must start on an interval of the plan, 0..79");
  EXPECT_NE(thrown<std::out_of_range>(solve(80, state, none)), "");
  EXPECT_NE(thrown<std::out_of_range>(solve(1000000, state, none)), "");
  BodyState bad = state;
  bad.com.x() = std::nan("");
  EXPECT_EQ(thrown<std::invalid_argument>(solve(0, bad, none)), "state.com [nan, 0, 0.45]: must be finite");
  bad = state;
  bad.ang_mom.z() = std::numeric_limits<double>::infinity();
  EXPECT_NE(thrown<std::invalid_argument>(solve(0, bad, none)).find("state.ang_mom"), std::string::npos);
  EXPECT_EQ(thrown<std::invalid_argument>(solve(0, state, {{99, Vector3d::Zero()}})),
            "stance foot of leg 99: the robot's legs are 0..3");
  EXPECT_NE(thrown<std::invalid_argument>(solve(0, state, {{-1, Vector3d::Zero()}})), "");
  EXPECT_EQ(thrown<std::invalid_argument>(solve(10, state, {{1, Vector3d(0.35, -0.2, 0.0)}})),
            "stance foot of leg 1 (RF): the leg is not in contact on interval 10");
  EXPECT_NE(thrown<std::invalid_argument>(solve(10, state, {{0, Vector3d(std::nan(""), 0.2, 0.0)}})), "");
  // The same legs down are taken.
  EXPECT_EQ(thrown<std::invalid_argument>(solve(10, state, {{0, Vector3d(0.35, 0.2, 0.0)}})), "");
}

TEST(Replanning, AWindowRefusesAKnotOrIntervalOutsideIt) {
  const auto s = scenarioFrom(trot());
  ReplanSettings replan;
  replan.horizon = 0.4;
  Replanner replanner(s, replan, quiet(*s));
  BodyState state;
  state.com = Vector3d(0.0, 0.0, 0.45);
  const WindowSolve window = replanner.solve(0, state, {});
  ASSERT_TRUE(window.result.usable());
  EXPECT_NO_THROW(window.comAt(20));
  EXPECT_NO_THROW(window.inputOn(19));
  EXPECT_EQ(thrown<std::out_of_range>([&] { window.comAt(21); }), "knot 21 is outside the window: its knots are 0..20");
  EXPECT_NE(thrown<std::out_of_range>([&] { window.comAt(-1); }), "");
  EXPECT_NE(thrown<std::out_of_range>([&] { window.comAt(1000000); }), "");
  EXPECT_EQ(thrown<std::out_of_range>([&] { window.inputOn(20); }),
            "interval 20 is outside the window: its intervals are 0..19");
  EXPECT_NE(thrown<std::out_of_range>([&] { window.inputOn(-5); }), "");
}

TEST(Replanning, WithoutAPushTheClosedLoopFollowsTheOpenLoopPlan) {
  const auto s = scenarioFrom(trot());
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_TRUE(run.first_plan.converged());
  ASSERT_EQ(run.ticks.size(), 80u);
  EXPECT_EQ(run.failedSolves(), 0);
  double worst = 0.0;
  for (const TickRecord& tick : run.ticks) {
    worst = std::max(worst, (tick.state.com - tick.planned_com).norm());
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT((run.final_state.com.head<2>() - Eigen::Vector2d(0.6, 0.0)).norm(), 0.01);
}

TEST(Replanning, WarmStartedWindowsTakeFewerIterationsThanColdOnes) {
  const auto s = scenarioFrom(trot());
  const ClosedLoopRun warm = runClosedLoop(s, quiet(*s), settings(true));
  const ClosedLoopRun cold = runClosedLoop(s, quiet(*s), settings(false));
  ASSERT_EQ(warm.ticks.size(), cold.ticks.size());
  int warm_iterations = 0, cold_iterations = 0;
  for (std::size_t k = 1; k < warm.ticks.size(); ++k) {
    EXPECT_TRUE(warm.ticks[k].warm);
    EXPECT_FALSE(cold.ticks[k].warm);
    warm_iterations += warm.ticks[k].iterations;
    cold_iterations += cold.ticks[k].iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
}

/// Per solver: the loop from the previous solution shifted, with its
/// multipliers, against the loop from the plain guess of every window.
class WarmStartBySolver : public ::testing::TestWithParam<std::string> {};

TEST_P(WarmStartBySolver, WarmStartedWindowsWithTheirMultipliersTakeFewerIterations) {
  const auto s = scenarioFrom(trot("solver: {name: " + GetParam() + "}\n"));
  const ClosedLoopRun warm = runClosedLoop(s, quiet(*s), settings(true));
  const ClosedLoopRun cold = runClosedLoop(s, quiet(*s), settings(false));
  ASSERT_TRUE(warm.first_plan.converged());
  ASSERT_EQ(warm.ticks.size(), cold.ticks.size());
  EXPECT_EQ(warm.failedSolves(), 0);
  EXPECT_EQ(cold.failedSolves(), 0);
  int warm_iterations = 0, cold_iterations = 0, fewer = 0, more = 0;
  for (std::size_t k = 1; k + 1 < warm.ticks.size(); ++k) {
    warm_iterations += warm.ticks[k].iterations;
    cold_iterations += cold.ticks[k].iterations;
    fewer += warm.ticks[k].iterations < cold.ticks[k].iterations;
    more += warm.ticks[k].iterations > cold.ticks[k].iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
  EXPECT_GT(fewer, more);
}

TEST_P(WarmStartBySolver, WithoutAPushTheClosedLoopFollowsTheOpenLoopPlan) {
  const auto s = scenarioFrom(trot("solver: {name: " + GetParam() + "}\n"));
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_TRUE(run.first_plan.converged());
  EXPECT_EQ(run.failedSolves(), 0);
  double worst = 0.0;
  for (const TickRecord& tick : run.ticks) worst = std::max(worst, (tick.state.com - tick.planned_com).norm());
  EXPECT_LT(worst, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Solvers, WarmStartBySolver, ::testing::Values("kleg-ipm", "ipopt"));

TEST(Replanning, WindowsOfOneShapeAreAssembledOnceBeforeTheLoop) {
  const auto s = scenarioFrom(trot());
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  EXPECT_GT(run.prepared_shapes, 0);
  // The trot repeats every 20 intervals: the windows from 30 to 40 are
  // those from 10 to 20 a cycle later, with the same feet down.
  EXPECT_LE(run.prepared_shapes, static_cast<int>(run.ticks.size()) - 10);
  // Every shape a tick meets was foreseen: no tick assembles.
  EXPECT_EQ(run.assembledWindows(), 0);
  for (const TickRecord& tick : run.ticks) EXPECT_EQ(tick.status, SolverStatus::kConverged);
}

TEST(Replanning, APreparedWindowSolvesAsOneAssembledInItsTick) {
  const auto s = scenarioFrom(trot("simulation:\n  pushes: {force: [0, 60, 0], start: 0.4, duration: 0.2}\n"));
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_GT(run.ticks.size(), 30u);
  // A tick after the push, solved again by a replanner that meets its shape
  // there first and assembles it from the measured state.
  const int k = 30;
  const TickRecord& tick = run.ticks[static_cast<std::size_t>(k)];
  const int first = static_cast<int>(std::lround(tick.time / s->gait.dt));
  std::map<int, Vector3d> feet;
  const TickRecord& before = run.ticks[static_cast<std::size_t>(k - 1)];
  for (std::size_t leg = 0; leg < before.input.contact.size(); ++leg)
    if (before.input.contact[leg]) feet[static_cast<int>(leg)] = before.input.foothold[leg];
  Replanner fresh(s, settings(true).replan, quiet(*s));
  for (auto foot = feet.begin(); foot != feet.end();)
    foot = fresh.inContact(first, foot->first) ? std::next(foot) : feet.erase(foot);
  Replanner prepared(s, settings(true).replan, quiet(*s));
  prepared.prepare(first, BodyState{}, feet);  // another state: the shape's, not its data
  const WindowSolve cold = fresh.solve(first, tick.state, feet);
  const WindowSolve from_prepared = prepared.solve(first, tick.state, feet);
  EXPECT_TRUE(cold.assembled);
  EXPECT_FALSE(from_prepared.assembled);
  ASSERT_TRUE(cold.result.converged());
  ASSERT_TRUE(from_prepared.result.converged());
  EXPECT_EQ(cold.result.iterations, from_prepared.result.iterations);
  EXPECT_NEAR(cold.result.objective, from_prepared.result.objective, 1e-9 * std::abs(cold.result.objective));
  EXPECT_LT((cold.result.x - from_prepared.result.x).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Replanning, ATickAtItsIterationCapIsMarkedAndAppliesItsLastIterate) {
  const auto s = scenarioFrom(trot("simulation:\n  pushes: {force: [0, 60, 0], start: 0.4, duration: 0.2}\n"));
  ClosedLoopSettings capped = settings(true);
  capped.replan.max_iterations = 2;
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), capped);
  ASSERT_TRUE(run.first_plan.converged());
  int at_cap = 0;
  for (const TickRecord& tick : run.ticks) {
    EXPECT_LE(tick.iterations, 2);
    if (tick.status == SolverStatus::kMaxIterations) {
      ++at_cap;
      EXPECT_FALSE(tick.held);
    }
  }
  EXPECT_GT(at_cap, 0);  // the push takes more than two iterations to answer
  EXPECT_EQ(run.failedSolves(), at_cap);
  capped.replan.max_iterations = -1;
  EXPECT_EQ(thrown<std::invalid_argument>([&] { runClosedLoop(s, quiet(*s), capped); }),
            "replanning: max_iterations: must be positive");
}

TEST(Replanning, WindowsSolvedToALooserToleranceMeetItInFewerIterations) {
  const auto s = scenarioFrom(trot("simulation:\n  pushes: {force: [0, 60, 0], start: 0.4, duration: 0.2}\n"));
  ClosedLoopSettings loose = settings(true);
  loose.replan.tolerance = 1e-4;
  const ClosedLoopRun tight = runClosedLoop(s, quiet(*s), settings(true));
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), loose);
  EXPECT_EQ(run.failedSolves(), 0);
  int tight_iterations = 0, loose_iterations = 0;
  for (const TickRecord& tick : tight.ticks) tight_iterations += tick.iterations;
  for (const TickRecord& tick : run.ticks) loose_iterations += tick.iterations;
  EXPECT_LT(loose_iterations, tight_iterations);
  const Eigen::Vector2d goal(0.6, 0.0);
  EXPECT_LT((run.final_state.com.head<2>() - goal).norm(), 0.05);
  loose.replan.tolerance = 1e-13;
  SolverOptions too_tight = quiet(*s);
  too_tight.tolerance = 1e-13;
  EXPECT_EQ(thrown<std::invalid_argument>([&] { runClosedLoop(s, quiet(*s), loose); }),
            "replanning: " + too_tight.validate());
}

TEST(Replanning, TheLoopRejectsAPushTheOpenLoopPlanDriftsUnder) {
  const auto s = scenarioFrom(trot("simulation:\n  pushes: {force: [0, 60, 0], start: 0.4, duration: 0.2}\n"));
  const ClosedLoopRun run = runClosedLoop(s, quiet(*s), settings(true));
  ASSERT_TRUE(run.first_plan.converged());
  const Eigen::Vector2d goal(0.6, 0.0);
  const double open_error = (run.open_loop.back().com.head<2>() - goal).norm();
  const double closed_error = (run.final_state.com.head<2>() - goal).norm();
  EXPECT_GT(open_error, 0.2);
  EXPECT_LT(closed_error, 0.05);
  EXPECT_LT(closed_error, open_error / 5);
}

}  // namespace
}  // namespace kleg::test
