/// kleg-ipm on optimized swings: P_λ,j is a state of knot j, and the
/// smoothness cost's second differences join knots j − 1..j + 1, so the
/// factorization stays a chain of one front per knot whose widest front is
/// that of drawn swings plus a constant, at every step: the work grows
/// linearly with the horizon.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kleg/solvers/ipm/staged_kkt.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

const std::string kTrot = std::string(KLEG_SOURCE_DIR) + "/examples/quadruped_trot.yaml";

struct Fronts {
  int count;
  int widest;
};

Fronts frontsOf(const std::string& dt, const std::string& swing) {
  const PlanningProblem pp =
      assemble(std::make_shared<Scenario>(loadScenarioFile(kTrot, {"gait.dt=" + dt, "robot.swing=" + swing})));
  const StagedKkt kkt(pp.problem, std::vector<char>(static_cast<std::size_t>(pp.problem.variableCount()), 0));
  EXPECT_EQ(kkt.frontCount(), pp.layout.knot_count) << swing << " at dt " << dt;
  return {kkt.frontCount(), kkt.widestFront()};
}

TEST(IpmSwings, OptimizedSwingsWidenTheFrontsByTheSameConstantAtEveryStep) {
  // Measured on this trot: 42 drawn, 60 optimized at every step (docs/model.md).
  constexpr int kWider = 18;
  std::vector<int> extra;
  for (const char* dt : {"0.02", "0.01", "0.005", "0.0025"}) {
    const Fronts drawn = frontsOf(dt, "drawn"), optimized = frontsOf(dt, "optimized");
    EXPECT_EQ(optimized.count, drawn.count);
    EXPECT_GT(optimized.widest, drawn.widest) << "dt " << dt;
    EXPECT_LE(optimized.widest, drawn.widest + kWider) << "dt " << dt;
    extra.push_back(optimized.widest - drawn.widest);
    std::printf("dt %-7s %5d fronts, widest %4d drawn, %4d optimized\n", dt, drawn.count, drawn.widest,
                optimized.widest);
  }
  for (int e : extra) EXPECT_EQ(e, extra.front()) << "the fronts widen by more on a finer grid";
}

}  // namespace
}  // namespace kleg::test
