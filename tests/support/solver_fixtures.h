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

/// x_0 = 1 and x_0 = 2 at once: no point satisfies both rows.
inline Problem contradictoryProblem() {
  VariableBlock block;
  block.name = "x";
  block.size = 1;
  block.lower = Eigen::VectorXd::Constant(1, -10.0);
  block.upper = Eigen::VectorXd::Constant(1, 10.0);
  block.initial = Eigen::VectorXd::Zero(1);
  std::vector<std::unique_ptr<ConstraintBlock>> rows;
  rows.push_back(std::make_unique<FixedValueConstraint>("one", std::vector<int>{0}, std::vector<double>{1.0}));
  rows.push_back(std::make_unique<FixedValueConstraint>("two", std::vector<int>{0}, std::vector<double>{2.0}));
  return Problem({block}, std::move(rows), {});
}

}  // namespace kleg::test
