#pragma once
/// The assembled nonlinear program, the one thing a solver adapter sees:
///
///   min f(x) = Σ_blocks ½ w ‖A x − b‖² + cᵀx   s.t.  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u
///
/// with the Jacobian of g and the Hessian of the Lagrangian σ∇²f + Σ λ_r ∇²g_r
/// in fixed sparse patterns (coordinate form, Hessian lower triangle). The
/// quadratic part of the objective is also available as residuals for
/// least-squares solvers; the linear term c (none unless setLinearCost gave
/// one: the ℓ1 penalty of the elastic problem, core/diagnosis/) is not.
///
/// x is partitioned into variable blocks (com, lin_mom, ang_mom, a force per
/// leg and phase, a foothold per contact): contiguous, in order, tiling 0..n.
/// Evaluations never throw; each returns an EvaluationStatus, and after a
/// failure its output is unspecified.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/nlp/evaluation_status.h"
#include "kleg/core/nlp/quadratic_cost.h"
#include "kleg/core/nlp/sparse_writer.h"
#include "kleg/core/nlp/stage_map.h"
#include "kleg/core/nlp/variable_block.h"

namespace kleg {

class Problem {
 public:
  /// Takes the blocks, records all patterns. Variable blocks must tile 0..n.
  Problem(std::vector<VariableBlock> variables, std::vector<std::unique_ptr<ConstraintBlock>> constraints,
          std::vector<QuadraticCost> costs);
  Problem(Problem&&) noexcept;
  Problem& operator=(Problem&&) noexcept;
  ~Problem();

  int variableCount() const { return variable_count_; }
  int constraintCount() const { return constraint_count_; }

  const Eigen::VectorXd& initialGuess() const { return initial_; }
  /// Replaces the point the solvers start from (a warm start); the patterns
  /// stay those recorded at assembly. Throws std::invalid_argument on a size mismatch.
  void setInitialGuess(const Eigen::VectorXd& x);
  /// A guess of the row multipliers y at the initial guess (the sign of
  /// solver.h's Lagrangian f + yᵀg), one per row: zero unless the model
  /// knows some. kleg-ipm starts from it. A new initial guess resets it.
  const Eigen::VectorXd& initialMultipliers() const { return initial_multipliers_; }
  /// Throws std::invalid_argument on a size mismatch.
  void setInitialMultipliers(const Eigen::VectorXd& y);
  /// New bounds for the rows of constraint block `block` (the fixed values
  /// of a boundary condition moved to another start); the patterns stay.
  /// Throws std::invalid_argument on a size mismatch.
  void setConstraintBounds(std::size_t block, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  /// New targets b of cost block `cost` (a reference at another time); A, w
  /// and the Hessian stay. Throws std::invalid_argument on a size mismatch.
  void setCostTargets(std::size_t cost, const std::vector<double>& targets);
  /// The linear term c of the objective, one coefficient per variable; its
  /// Hessian is zero. Throws std::invalid_argument on a size mismatch.
  void setLinearCost(const Eigen::VectorXd& c);
  /// c, or empty when the objective has no linear term.
  const Eigen::VectorXd& linearCost() const { return linear_; }
  const Eigen::VectorXd& variableLower() const { return x_lower_; }
  const Eigen::VectorXd& variableUpper() const { return x_upper_; }
  const Eigen::VectorXd& constraintLower() const { return g_lower_; }
  const Eigen::VectorXd& constraintUpper() const { return g_upper_; }

  /// The partition of x, in order: block b holds x[offset, offset + size).
  const std::vector<VariableBlock>& variableBlocks() const { return variables_; }
  /// The index in variableBlocks() of the block that holds x[index].
  std::size_t variableBlockOf(int index) const;
  /// The finer partition of x into the blocks' elements (c_i, l_i, k_i, F_λ,i,
  /// S_λ,p: 3 each), in order: the natural parameter blocks of a solver that
  /// stores derivatives dense per block.
  const std::vector<VariableRange>& variableElements() const { return elements_; }
  /// The index in variableElements() of the element that holds x[index].
  std::size_t variableElementOf(int index) const;
  /// "com[12]": a variable by its block's name and its index in the block.
  std::string variableName(int index) const;

  /// The stage of each variable, for solvers that exploit the time
  /// structure; until the assembler says otherwise, one stage holds all.
  const StageMap& stages() const { return stages_; }
  /// Replaces the stage map; it must describe every variable (else throws).
  void setStages(StageMap stages);

  EvaluationStatus objective(const double* x, double* f) const;
  /// f(x) for reports: NaN where it cannot be evaluated.
  double objective(const double* x) const;
  EvaluationStatus objectiveGradient(const double* x, double* gradient) const;
  EvaluationStatus constraints(const double* x, double* g) const;

  const SparsityPattern& jacobianPattern() const { return jacobian_; }
  /// Which of J's values an evaluation writes.
  enum class JacobianPart {
    kAll,      ///< every block's
    kVarying,  ///< those of the blocks with Hessian entries; the others' are left as they are
  };
  /// J's values at x. A block that emits no Hessian entry is linear: its
  /// values do not depend on x, and kVarying leaves them as the last kAll
  /// into the same array wrote them (the blocks' data unchanged since).
  EvaluationStatus jacobianValues(const double* x, double* values, JacobianPart part = JacobianPart::kAll) const;
  /// True when some block is linear (kVarying then writes fewer values).
  bool hasLinearBlocks() const;

  /// Lower triangle of σ∇²f + Σ_r λ_r ∇²g_r.
  const SparsityPattern& hessianPattern() const { return hessian_; }
  EvaluationStatus hessianValues(const double* x, double objective_factor, const double* multipliers,
                                 double* values) const;

  /// The quadratic part of the objective as residuals: ½ Σ r_j², r = √w (A x − b).
  int residualCount() const { return residual_count_; }
  EvaluationStatus residuals(const double* x, double* r) const;
  /// ∂r/∂x: constant.
  const SparsityPattern& residualJacobianPattern() const { return residual_jacobian_; }
  const std::vector<double>& residualJacobianValues() const { return residual_jacobian_values_; }

  /// Largest violation of any constraint row or variable bound (unscaled);
  /// +∞ where g cannot be evaluated.
  double maxViolation(const double* x) const;
  /// The same with g(x) given, evaluated by the caller.
  double maxViolation(const double* x, const double* g) const;
  /// Per constraint row, how far g(x) lies outside its bounds (0 within
  /// them), unscaled; +∞ on every row of a block that cannot be evaluated at
  /// x, and on a row that is not finite.
  Eigen::VectorXd rowViolations(const double* x) const;
  /// The objective split by term name (lin_mom, ang_mom, force, foothold, ...).
  std::map<std::string, double> objectiveTerms(const double* x) const;

  // Layout, for inspection and tests.
  const std::vector<std::unique_ptr<ConstraintBlock>>& constraintBlocks() const { return constraints_; }
  int constraintOffset(std::size_t block) const { return constraint_offsets_[block]; }
  const std::vector<QuadraticCost>& costBlocks() const { return costs_; }

 private:
  double costValue(const QuadraticCost& cost, const double* x) const;
  /// The constraint block that holds row `row` of g.
  std::size_t constraintBlockOf(int row) const;
  int variable_count_ = 0;
  int constraint_count_ = 0;
  int residual_count_ = 0;
  std::vector<VariableBlock> variables_;
  std::vector<VariableRange> elements_;
  StageMap stages_;
  std::vector<std::unique_ptr<ConstraintBlock>> constraints_;
  std::vector<int> constraint_offsets_;
  std::vector<QuadraticCost> costs_;

  Eigen::VectorXd initial_, initial_multipliers_, x_lower_, x_upper_, g_lower_, g_upper_;
  Eigen::VectorXd linear_;  ///< c; empty: none

  SparsityPattern jacobian_;
  std::vector<int> jacobian_slots_;
  std::vector<int> jacobian_counts_;  // entries emitted per block
  std::vector<int> jacobian_block_start_;  // block b's values: [start[b], start[b + 1]), its rows' in the pattern

  SparsityPattern hessian_;
  std::vector<int> hessian_slots_;
  std::vector<int> hessian_counts_;       // per constraint block
  std::vector<double> cost_hessian_;      // w AᵀA values, in the cost's emitted order
  int cost_hessian_first_slot_ = 0;       // cost entries come after the constraint entries

  SparsityPattern residual_jacobian_;
  std::vector<double> residual_jacobian_values_;
};

}  // namespace kleg
