#pragma once
/// The elastic problem of a plan (docs/solvers.md, "Diagnosis"): the plan's
/// problem with the dynamics and the initial state hard and every other
/// constraint family given non-negative slacks,
///
///   min  ε f(x) + Σ_rows w_family · share_row · (s⁺ + s⁻) / scale_row
///   s.t. the hard rows,  l ≤ g(x) − s⁺ + s⁻ ≤ u,  s± ≥ 0,
///
/// where share_row is dt/T for a row that samples time (so that no family is
/// blamed for its number of knots) and 1 else, and scale_row the family's
/// scale in the row's unit (forces by m g, lengths by the reach box's half
/// size), so that no family is blamed for its units. F^z ≤ f_max, a bound of
/// the plan's problem, is a row here. It is always feasible: its optimum
/// says which families cannot hold together, and by how much.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "kleg/core/diagnosis/constraint_family.h"
#include "kleg/core/nlp/problem.h"
#include "kleg/core/problem/planning_problem.h"

namespace kleg {

/// ε: the plan's own objective, small, only picks one of the elastic optima
/// (and keeps the forces and momenta of the rows without slack from
/// drifting, which makes kleg-ipm converge in a few tens of iterations).
constexpr double kElasticObjectiveWeight = 1e-3;

/// One slack variable.
struct SlackVariable {
  std::size_t block = 0;  ///< the elastic problem's constraint block of its row
  int row = 0;            ///< within the block
  int sign = 1;           ///< +1: s⁺ lets g exceed u; −1: s⁻ lets g fall below l
  Family family = Family::kOther;
  double scale = 1.0;     ///< the family's scale in the row's unit
};

/// The problem and where its slacks are. It reads the constraint blocks of
/// the PlanningProblem it was made from, which must outlive it.
struct ElasticProblem {
  Problem problem;        ///< x of the plan's problem first, then the slacks
  int slack_offset = 0;   ///< the plan problem's variable count: s_k is x[slack_offset + k]
  std::vector<SlackVariable> slacks;
  /// Blocks of the plan's problem keep their index; the force limit rows, when
  /// there are any, are the block after them; -1 when there are none.
  int force_limit_block = -1;
};

/// Its initial guess is the plan's, with each slack what its row needs there.
ElasticProblem elasticProblem(const PlanningProblem& problem, double objective_weight = kElasticObjectiveWeight);

/// The plan's `x` with each slack as large as its row needs there.
Eigen::VectorXd elasticStart(const ElasticProblem& elastic, const Eigen::VectorXd& x);

}  // namespace kleg
