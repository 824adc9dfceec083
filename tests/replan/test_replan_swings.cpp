/// Receding-horizon replanning with robot.swing: optimized: the windows of
/// examples/quadruped_mpc.yaml, pushed as the example pushes them, each
/// keep their swing feet in their reach boxes and above the ground, and on
/// flat ground windows of one shape are still assembled once, before the
/// loop.

#include <gtest/gtest.h>

#include "support/mpc_example.h"

namespace kleg::test {
namespace {

TEST(ReplanningSwings, EveryWindowOfThePushedTrotKeepsItsSwingFeetInTheirBoxesAboveTheGround) {
  const MpcExample example = runMpcExample("robot.swing=optimized");
  const auto& s = example.scenario;
  const ClosedLoopRun& run = example.run;
  ASSERT_TRUE(run.first_plan.converged()) << run.first_plan.brief();
  ASSERT_EQ(static_cast<int>(run.ticks.size()), s->gait.intervalCount());  // to the end, a tick per interval
  EXPECT_EQ(run.failedSolves(), 0);
  int checked = 0;
  for (const TickRecord& tick : run.ticks) {
    if (tick.held) continue;  // the last interval runs on the plan before it
    ++checked;
    // The windows from the last swing's last interval on (the air run a
    // single interval: no P) and through the closing 0.2 s settle have none.
    const bool settling = tick.time > s->gait.duration() - 0.2 - s->gait.dt - 1e-9;
    EXPECT_EQ(tick.swing.knots > 0, !settling) << "t = " << tick.time;
    EXPECT_LE(tick.swing.reach.value, 1e-6) << "t = " << tick.time << ", leg " << tick.swing.reach.leg;
    EXPECT_GE(tick.swing.clearance.value, -1e-6) << "t = " << tick.time << ", leg " << tick.swing.clearance.leg;
    EXPECT_GE(tick.swing.reach.time, tick.time);  // absolute times, from the window's start on
  }
  EXPECT_GT(checked, 100);
  const SwingCheck worst = run.worstSwings();
  EXPECT_LE(worst.reach.value, 1e-6);
  EXPECT_GE(worst.clearance.value, -1e-6);
  EXPECT_EQ(run.assembledWindows(), 0);  // every shape was prepared before the loop
  EXPECT_LT(run.prepared_shapes, static_cast<int>(run.ticks.size()) / 2);
}

}  // namespace
}  // namespace kleg::test
