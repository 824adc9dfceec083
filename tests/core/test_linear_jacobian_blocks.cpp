/// A constraint block without Hessian entries is linear: its Jacobian does
/// not depend on x, and Problem::jacobianValues with JacobianPart::kVarying
/// leaves its values as the last full evaluation wrote them. On the trot
/// the friction, reach and initial-state blocks are the linear ones.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/phases/scenario_loader.h"

namespace kleg::test {
namespace {

PlanningProblem trot() {
  return assemble(std::make_shared<const Scenario>(
      loadScenarioFile(std::string(KLEG_EXAMPLES_DIR) + "/quadruped_trot.yaml")));
}

std::vector<double> fullJacobian(const Problem& problem, const Eigen::VectorXd& x) {
  std::vector<double> values(static_cast<std::size_t>(problem.jacobianPattern().nonZeros()));
  EXPECT_TRUE(problem.jacobianValues(x.data(), values.data()).ok());
  return values;
}

TEST(LinearJacobianBlocks, TheVaryingPartLeavesTheTrotsLinearRowsUnwritten) {
  const PlanningProblem pp = trot();
  const Problem& problem = pp.problem;
  ASSERT_TRUE(problem.hasLinearBlocks());
  const Eigen::VectorXd& x = problem.initialGuess();
  const std::vector<double> all = fullJacobian(problem, x);
  std::vector<double> varying(all.size(), std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(problem.jacobianValues(x.data(), varying.data(), Problem::JacobianPart::kVarying).ok());
  int unwritten = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (std::isnan(varying[k])) ++unwritten;
    else EXPECT_EQ(varying[k], all[k]) << "entry " << k;
  }
  EXPECT_EQ(all.size(), 11449u);
  EXPECT_EQ(unwritten, 3937) << "the friction, reach and initial-state blocks' entries";
}

TEST(LinearJacobianBlocks, ElsewhereTheUnwrittenValuesAreStillTheJacobian) {
  const PlanningProblem pp = trot();
  const Problem& problem = pp.problem;
  const Eigen::VectorXd& x0 = problem.initialGuess();
  // Another point: each variable moved by up to 0.05 (forces, positions and momenta alike).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> move(-0.05, 0.05);
  Eigen::VectorXd x1 = x0;
  for (Eigen::Index j = 0; j < x1.size(); ++j) x1[j] += move(random);
  const std::vector<double> at_x1 = fullJacobian(problem, x1);
  // What kleg-ipm keeps: the values of x0, then the varying part at x1.
  std::vector<double> kept = fullJacobian(problem, x0);
  int changed = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) changed += kept[k] != at_x1[k];
  ASSERT_GT(changed, 0) << "the dynamics' Jacobian depends on x";
  ASSERT_TRUE(problem.jacobianValues(x1.data(), kept.data(), Problem::JacobianPart::kVarying).ok());
  EXPECT_EQ(kept, at_x1);
}

}  // namespace
}  // namespace kleg::test
