/// A plan that breaks its constraints says where: the worst violated row of
/// each (block, phase, leg), located in time and given in the row's unit.
/// The solved trot is pushed off its constraints in known ways, by known
/// amounts, and the report must name exactly those.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "kleg/core/output/violation_report.h"
#include "support/block_factory.h"
#include "support/solver_fixtures.h"
#include "support/test_scenarios.h"

namespace kleg::test {
namespace {

constexpr int kLegLF = 0;
constexpr int kLegRH = 3;

/// The small trot with a normal force limit, so that F^z has a bound.
std::string limitedTrot() {
  return quadrupedRobot(30.0, "  max_normal_force: 300\n") +
         "task: {start: [0.0, 0.0], goal: [0.3, 0.0]}\n"
         "gait:\n  dt: 0.05\n  phases:\n"
         "    - {type: stance, duration: 0.2}\n"
         "    - {type: support, legs: [0, 3], duration: 0.3}\n"
         "    - {type: support, legs: [1, 2], duration: 0.3}\n"
         "    - {type: stance, duration: 0.2}\n";
}

class ViolationReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new PlanningProblem(problemFrom(limitedTrot()));
    const SolverResult result = solveQuietly(*problem_);
    ASSERT_TRUE(result.converged()) << result.brief();
    solution_ = new Eigen::VectorXd(result.x);
  }
  static void TearDownTestSuite() {
    delete problem_;
    delete solution_;
  }
  static PlanningProblem* problem_;
  static Eigen::VectorXd* solution_;
};
PlanningProblem* ViolationReportTest::problem_ = nullptr;
Eigen::VectorXd* ViolationReportTest::solution_ = nullptr;

TEST_F(ViolationReportTest, AConvergedPlanHasNoneBeyondTheTolerance) {
  const ViolationReport report = reportViolations(*problem_, *solution_);
  EXPECT_TRUE(report.worst.empty());
  EXPECT_EQ(report.violated, 0);
  EXPECT_LE(report.max_violation, problem_->scenario->solver.tolerance);
  EXPECT_DOUBLE_EQ(report.max_violation, problem_->problem.maxViolation(solution_->data()));
  const std::string text = violationText(*problem_, report);
  EXPECT_EQ(text.rfind("constraints: all hold within solver.tolerance 1e-06 (worst ", 0), 0u) << text;
}

TEST_F(ViolationReportTest, ASidewaysForceIsNamedAsFrictionOfItsLegPhaseAndTime) {
  // Interval 5 lies in phase 1 (support LF RH, intervals 4..9).
  const int interval = 5;
  Eigen::VectorXd x = *solution_;
  const int force = problem_->layout.forceIndex(interval, kLegRH);
  ASSERT_GE(force, 0);
  x.segment<3>(force) = Eigen::Vector3d(100.0, 0.0, 10.0);  // μ f_n − f_t1 = 7 − 100
  const ViolationReport report = reportViolations(*problem_, x);
  ASSERT_FALSE(report.worst.empty());
  const Violation& worst = report.worst.front();
  EXPECT_EQ(worst.block, "friction");
  EXPECT_EQ(worst.leg, kLegRH);
  EXPECT_EQ(worst.phase, 1);
  EXPECT_DOUBLE_EQ(worst.time, interval * 0.05);
  EXPECT_EQ(worst.unit, "N");
  EXPECT_EQ(worst.what, "μ f_n ≥ f_t1");
  EXPECT_NEAR(worst.violation, 100.0 - 0.7 * 10.0, 1e-6);
  EXPECT_EQ(describeViolation(*problem_, worst),
            "friction RH, phase 1 support, t = 0.25 s: 93 N (μ f_n ≥ f_t1)");
  // The force breaks the dynamics of its interval too: l jumps by Δt ΔF.
  bool dynamics = false;
  for (const Violation& v : report.worst)
    if (v.block == "dynamics") {
      dynamics = true;
      EXPECT_EQ(v.phase, 1);
      EXPECT_EQ(v.leg, -1);
      EXPECT_DOUBLE_EQ(v.time, interval * 0.05);
      EXPECT_EQ(v.unit, "kg·m/s");
    }
  EXPECT_TRUE(dynamics);
}

TEST_F(ViolationReportTest, AFootholdAboveTheGroundIsNamedByItsLegAndRun) {
  Eigen::VectorXd x = *solution_;
  const auto& runs = problem_->layout.schedule->runs();
  std::size_t run = 0;
  while (run < runs.size() && !(runs[run].leg == kLegLF && runs[run].first > 0)) ++run;
  ASSERT_LT(run, runs.size());
  x[problem_->layout.foothold[run] + 2] += 0.2;
  const ViolationReport report = reportViolations(*problem_, x);
  bool found = false;
  for (const Violation& v : report.worst) {
    if (v.block != "terrain contact") continue;
    found = true;
    EXPECT_EQ(v.leg, kLegLF);
    EXPECT_DOUBLE_EQ(v.time, runs[run].first * 0.05);
    EXPECT_NEAR(v.violation, 0.2, 1e-9);
    EXPECT_EQ(v.unit, "m");
    EXPECT_EQ(v.what, "S_z = h(S_x, S_y)");
  }
  EXPECT_TRUE(found);
}

TEST_F(ViolationReportTest, ABrokenBoundIsNamedByItsVariable) {
  const int interval = 2;  // phase 0, stance
  Eigen::VectorXd x = *solution_;
  const int force = problem_->layout.forceIndex(interval, kLegLF);
  x[force + 2] = 350.0;  // f_max = 300
  const ViolationReport report = reportViolations(*problem_, x);
  ASSERT_FALSE(report.worst.empty());
  const Violation& worst = report.worst.front();
  EXPECT_EQ(worst.block, kBoundsBlock);
  EXPECT_EQ(worst.row, -1);
  EXPECT_EQ(worst.variable, force + 2);
  EXPECT_EQ(worst.leg, kLegLF);
  EXPECT_EQ(worst.phase, 0);
  EXPECT_DOUBLE_EQ(worst.time, interval * 0.05);
  EXPECT_EQ(worst.what, "F_z ≤ 300");
  EXPECT_NEAR(worst.violation, 50.0, 1e-9);
}

TEST_F(ViolationReportTest, TheBoundaryConditionsNameTheStateTheyFix) {
  Eigen::VectorXd x = *solution_;
  x[problem_->layout.linMomIndex(0) + 1] += 3.0;
  const ViolationReport report = reportViolations(*problem_, x);
  bool found = false;
  for (const Violation& v : report.worst) {
    if (v.block != "initial state") continue;
    found = true;
    EXPECT_EQ(v.what, "l_y");
    EXPECT_EQ(v.unit, "kg·m/s");
    EXPECT_DOUBLE_EQ(v.time, 0.0);
    EXPECT_EQ(v.phase, 0);
    EXPECT_NEAR(v.violation, 3.0, 1e-9);
  }
  EXPECT_TRUE(found);
}

TEST_F(ViolationReportTest, OneEntryPerBlockPhaseAndLegWorstFirstAndAtMostTen) {
  Eigen::VectorXd x = *solution_;
  // Every force doubled: the dynamics of every interval break, and the
  // normal limit wherever the doubled force passes it.
  for (int f : problem_->layout.force)
    if (f >= 0) x.segment<3>(f) *= 2.0;
  const ViolationReport report = reportViolations(*problem_, x);
  ASSERT_FALSE(report.worst.empty());
  EXPECT_LE(report.worst.size(), kReportedViolations);
  EXPECT_GE(report.groups, static_cast<int>(report.worst.size()));
  EXPECT_GE(report.violated, report.groups);
  std::set<std::tuple<std::string, int, int>> seen;
  for (std::size_t k = 0; k < report.worst.size(); ++k) {
    const Violation& v = report.worst[k];
    EXPECT_TRUE(seen.insert({v.block, v.phase, v.leg}).second) << v.block;
    if (k > 0) {
      EXPECT_GE(report.worst[k - 1].violation, v.violation);
    }
    EXPECT_GT(v.violation, report.tolerance);
  }
  EXPECT_DOUBLE_EQ(report.worst.front().violation, report.max_violation);
}

TEST_F(ViolationReportTest, AStateThatIsNotFiniteBreaksItsRowsWithoutBound) {
  Eigen::VectorXd x = *solution_;
  const int knot = 12;  // phase 2 (support RF LH, intervals 10..15)
  x[problem_->layout.comIndex(knot) + 2] = std::numeric_limits<double>::quiet_NaN();
  const ViolationReport report = reportViolations(*problem_, x);
  ASSERT_FALSE(report.worst.empty());
  EXPECT_TRUE(std::isinf(report.max_violation));
  const Violation& worst = report.worst.front();
  EXPECT_TRUE(std::isinf(worst.violation));
  EXPECT_EQ(worst.phase, 2);
  EXPECT_EQ(describeViolation(*problem_, worst).find("inf"), describeViolation(*problem_, worst).find(": ") + 2)
      << describeViolation(*problem_, worst);
}

TEST_F(ViolationReportTest, EveryBlockKnowsThePhaseThatAddedIt) {
  const Layout& layout = problem_->layout;
  const auto& blocks = problem_->problem.constraintBlocks();
  ASSERT_EQ(layout.constraint_phase.size(), blocks.size());
  int dynamics = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const ConstraintBlock& block = *blocks[b];
    const int phase = layout.constraint_phase[b];
    if (block.name() == "dynamics" || block.name() == "friction" || block.name() == "reachability") {
      ASSERT_GE(phase, 0) << block.name();
      const PhaseSpan& span = layout.spans[static_cast<std::size_t>(phase)];
      for (int r = 0; r < block.rows(); ++r) {
        const int interval = block.describeRow(r).interval;
        EXPECT_GE(interval, span.first_interval);
        EXPECT_LT(interval, span.end_interval);
      }
      dynamics += block.name() == "dynamics";
    } else {
      EXPECT_EQ(phase, -1) << block.name();
    }
  }
  EXPECT_EQ(dynamics, 4);
}

/// Every block of the factory describes each of its rows: by more than its
/// number, with a unit and its interval or knot, and within the block's own rows.
TEST(RowMeaning, EveryBlockVariantDescribesItsRows) {
  for (const BlockVariant& variant : blockVariants()) {
    const BlockUnderTest under = variant.make();
    const ConstraintBlock* block = under.constraint();
    if (!block) continue;
    SCOPED_TRACE(variant.name);
    for (int r = 0; r < block->rows(); ++r) {
      const RowMeaning meaning = block->describeRow(r);
      EXPECT_NE(meaning.what.rfind("row ", 0), 0u) << r;
      if (meaning.variable < 0) {
        EXPECT_FALSE(meaning.unit.empty()) << r;
        EXPECT_TRUE(meaning.interval >= 0 || meaning.knot >= 0) << r;  // a swing foot's row is at a knot
      } else {
        EXPECT_LT(meaning.variable, under.problem.variableCount()) << r;
      }
    }
  }
}

}  // namespace
}  // namespace kleg::test
