#pragma once
/// Solving in tests: quiet options from the scenario, and a problem no
/// solver may report as solved.

#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "kleg/core/blocks/fixed_value_constraint.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/solvers/solver_registry.h"
#include "support/boxed_variables.h"

namespace kleg::test {

inline SolverOptions quietOptions(const PlanningProblem& pp) {
  SolverOptions options = pp.scenario->solver;
  options.verbose = false;
  return options;
}

inline SolverResult solveQuietly(const PlanningProblem& pp, const std::string& solver = "ipopt") {
  return makeSolver(solver)->solve(pp.problem, quietOptions(pp));
}

/// Ipopt's optimum of the same problem: the reference the other adapters meet.
inline double ipoptObjective(const PlanningProblem& pp) {
  const SolverResult reference = solveQuietly(pp, "ipopt");
  EXPECT_TRUE(reference.converged()) << reference.brief();
  return reference.objective;
}

/// A solve that prints its progress into `log`.
inline SolverResult solveLogged(const PlanningProblem& pp, const std::string& solver, std::string& log) {
  std::ostringstream stream;
  SolverOptions options = quietOptions(pp);
  options.verbose = true;
  options.log = &stream;
  SolverResult result = makeSolver(solver)->solve(pp.problem, options);
  log = stream.str();
  return result;
}

/// x_0 + x_1 + x_2 + y_0 = 4 as one row.
class SumIsFour : public ConstraintBlock {
 public:
  SumIsFour() : ConstraintBlock("sum", 1) { lower_[0] = upper_[0] = 4.0; }
  void values(const double* x, double* g) const override { g[0] = x[0] + x[1] + x[2] + x[3]; }
  void jacobian(const double*, SparseWriter& jacobian) const override {
    for (int j = 0; j < 4; ++j) jacobian.add(0, j, 1.0);
  }
  void hessian(const double*, const double*, SparseWriter&) const override {}  // linear
};

/// min ½ ((x_0 − 1)² + (x_1 − 5)² + (x_2 + 1)²) s.t. x_0 + x_1 + x_2 + y_0 = 4,
/// with x_1 fixed at 2 by its bounds inside block x and block y fixed at 3:
/// the optimum is x = (0.5, 2, −1.5), objective 4.75.
inline Problem partlyFixedProblem() {
  VariableBlock x;
  x.name = "x";
  x.size = 3;
  x.offset = 0;
  x.lower = Eigen::Vector3d(-10.0, 2.0, -10.0);
  x.upper = Eigen::Vector3d(10.0, 2.0, 10.0);
  x.initial = Eigen::Vector3d(0.0, 2.0, 0.0);
  VariableBlock y;
  y.name = "y";
  y.size = 1;
  y.offset = 3;
  y.lower = y.upper = y.initial = Eigen::VectorXd::Constant(1, 3.0);
  std::vector<std::unique_ptr<ConstraintBlock>> rows;
  rows.push_back(std::make_unique<SumIsFour>());
  QuadraticCost cost{"pull", CostTerm::kOther, 1.0, {}, {}};
  const double target[3] = {1.0, 5.0, -1.0};
  cost.addTracking(0, target, 3);
  return Problem({x, y}, std::move(rows), {cost});
}

/// x_0 = 1 and x_0 = 2 at once: no point satisfies both rows.
inline Problem contradictoryProblem() {
  const VariableBlock block = boxedVariables("x", 1);
  std::vector<std::unique_ptr<ConstraintBlock>> rows;
  rows.push_back(std::make_unique<FixedValueConstraint>("one", std::vector<int>{0}, std::vector<double>{1.0}));
  rows.push_back(std::make_unique<FixedValueConstraint>("two", std::vector<int>{0}, std::vector<double>{2.0}));
  return Problem({block}, std::move(rows), {});
}

}  // namespace kleg::test
