#include "kleg/solvers/ceres/ceres_solver.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "kleg/solvers/constraint_rows.h"
#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {
namespace {

/// Augmented-Lagrangian schedule. ρ multiplies squared constraint values
/// against the objective's squared residuals (both ½‖·‖²), so it is a pure
/// number; it starts moderate so the first inner solve stays well conditioned.
constexpr double kInitialPenalty = 1e3;
constexpr double kPenaltyGrowth = 10.0;
/// ρ stops here: beyond it the normal equations lose about log10(ρ) digits.
constexpr double kMaxPenalty = 1e10;
/// The penalty grows unless the violation fell below this fraction of the last one.
constexpr double kRequiredDecrease = 0.25;
constexpr int kMaxOuterIterations = 30;
/// A free variable bounded on both sides (a phase duration) scales the rates
/// of the dynamics rows it enters: at ρ = 10³ the first inner solve trades
/// those rows against the objective and the durations wander into another
/// local minimum (0.02 % above Ipopt's on the timed trot), so such a problem
/// starts at ρ = 10⁶. Its optimum is also sensitive to the violation left
/// (a relative 2·10⁻⁵ of the objective at 2·10⁻⁷ on the timed hexapod), so
/// the outer loop drives the violation a decade below the tolerance.
constexpr double kTwoSidedInitialPenalty = 1e6;
constexpr double kTwoSidedViolationShare = 0.1;

/// Whether some free variable has both bounds finite.
bool hasTwoSidedBound(const Problem& problem) {
  const Eigen::VectorXd& lower = problem.variableLower();
  const Eigen::VectorXd& upper = problem.variableUpper();
  for (Eigen::Index j = 0; j < lower.size(); ++j)
    if (lower[j] < upper[j] && std::isfinite(lower[j]) && std::isfinite(upper[j])) return true;
  return false;
}

/// Inner (Levenberg–Marquardt) stopping tests: tight, since the multiplier
/// update is only as good as the inner minimum it starts from.
constexpr double kInnerFunctionTolerance = 1e-14;   ///< relative cost change
constexpr double kInnerGradientTolerance = 1e-12;   ///< projected gradient, max norm
constexpr double kInnerParameterTolerance = 1e-12;  ///< relative step
constexpr int kThreads = 1;

/// g(x), its Jacobian and the objective residuals r(x), computed once per
/// point Ceres visits; every residual block reads its row from here. Ceres
/// writes the point into `x` (the parameter blocks are its elements)
/// before it calls PrepareForEvaluation. After a failed evaluation the residual
/// blocks return false, Ceres' way to reject a point.
class EvaluationCache : public ceres::EvaluationCallback {
 public:
  EvaluationCache(const Problem& problem, std::vector<double>& x, Stopwatch& stopwatch, EvaluationFailure& failure)
      : problem_(problem), x_(x), stopwatch_(stopwatch), failure_(failure),
        g_(static_cast<std::size_t>(problem.constraintCount())),
        r_(static_cast<std::size_t>(problem.residualCount())),
        jacobian_(static_cast<std::size_t>(problem.jacobianPattern().nonZeros())) {}

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    stopwatch_.time([&] {
      if (new_evaluation_point || !has_values_) {
        valid_ = failure_.record(problem_.constraints(x_.data(), g_.data())) &&
                 failure_.record(problem_.residuals(x_.data(), r_.data()));
        has_values_ = true;
        has_jacobian_ = false;
      }
      if (valid_ && evaluate_jacobians && !has_jacobian_) {
        valid_ = failure_.record(problem_.jacobianValues(x_.data(), jacobian_.data()));
        has_jacobian_ = true;
      }
      return valid_;
    });
  }

  /// Whether the current point evaluated.
  bool valid() const { return valid_; }
  double constraint(int row) const { return g_[static_cast<std::size_t>(row)]; }
  double residual(int row) const { return r_[static_cast<std::size_t>(row)]; }
  double jacobian(int entry) const { return jacobian_[static_cast<std::size_t>(entry)]; }
  double residualJacobian(int entry) const {
    return problem_.residualJacobianValues()[static_cast<std::size_t>(entry)];
  }

 private:
  const Problem& problem_;
  std::vector<double>& x_;
  Stopwatch& stopwatch_;
  EvaluationFailure& failure_;
  std::vector<double> g_, r_, jacobian_;
  bool has_values_ = false;
  bool has_jacobian_ = false;
  bool valid_ = false;
};

/// Ends an inner solve after a failed evaluation instead of letting the
/// trust region shrink around it.
class StopOnFailure : public ceres::IterationCallback {
 public:
  explicit StopOnFailure(const EvaluationFailure& failure) : failure_(failure) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return failure_.failed() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const EvaluationFailure& failure_;
};

/// ρ and one multiplier per constraint term, shared by all residual blocks
/// and changed only between inner solves.
struct Multipliers {
  double penalty = kInitialPenalty;
  std::vector<double> values;
};

/// Where one Jacobian entry of a row lands: its entry in the row's pattern,
/// the residual block's parameter block, and the column within that block.
struct EntryPlace {
  int entry;
  int parameter;
  int column;
};

/// The parameter blocks a row depends on (the elements that hold its free
/// scalars, in order) and where each of its free entries goes.
struct RowTerm {
  std::vector<int> blocks;  ///< indices into Problem::variableElements()
  std::vector<EntryPlace> places;
};

/// One scalar residual on one row: an objective residual r_j, or the penalty
/// of a constraint side c (constraint_rows.h), √ρ (c + λ/ρ) for an equality
/// and √ρ max(0, c + μ/ρ) for an inequality side. Its parameter blocks are
/// the elements that hold the row's free scalars; its Jacobian is the
/// row's entries in those blocks and zero elsewhere.
class TermResidual : public ceres::CostFunction {
 public:
  /// An objective residual.
  TermResidual(const EvaluationCache& cache, const Multipliers& multipliers, int row, RowTerm term,
               const std::vector<VariableRange>& blocks)
      : TermResidual(cache, multipliers, row, std::move(term), blocks, {}, -1) {}
  /// The penalty of `side`, whose multiplier is Multipliers::values[index].
  TermResidual(const EvaluationCache& cache, const Multipliers& multipliers, const ConstraintSide& side, int index,
               RowTerm term, const std::vector<VariableRange>& blocks)
      : TermResidual(cache, multipliers, side.row, std::move(term), blocks, side, index) {}

  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    if (!cache_.valid()) return false;
    if (index_ < 0) {
      residuals[0] = cache_.residual(row_);
      fill(jacobians, 1.0, [this](int entry) { return cache_.residualJacobian(entry); });
      return true;
    }
    const double rho = multipliers_.penalty;
    const double shift = multipliers_.values[static_cast<std::size_t>(index_)] / rho;
    const double shifted = side_.value(cache_.constraint(row_)) + shift;
    const bool equality = side_.kind == ConstraintSide::Kind::kEquality;
    const double value = equality ? shifted : std::max(0.0, shifted);
    residuals[0] = std::sqrt(rho) * value;
    const double slope = equality || value > 0.0 ? side_.sign() * std::sqrt(rho) : 0.0;  // ∂residual/∂g
    fill(jacobians, slope, [this](int entry) { return cache_.jacobian(entry); });
    return true;
  }

 private:
  TermResidual(const EvaluationCache& cache, const Multipliers& multipliers, int row, RowTerm term,
               const std::vector<VariableRange>& blocks, const ConstraintSide& side, int index)
      : cache_(cache), multipliers_(multipliers), row_(row), places_(std::move(term.places)), side_(side),
        index_(index) {
    set_num_residuals(1);
    for (int b : term.blocks) mutable_parameter_block_sizes()->push_back(blocks[static_cast<std::size_t>(b)].size);
  }

  /// jacobians[p] = slope · the row's entries in block p, zero elsewhere.
  template <typename Entry>
  void fill(double** jacobians, double slope, Entry&& entry) const {
    if (jacobians == nullptr) return;
    for (std::size_t p = 0; p < parameter_block_sizes().size(); ++p)
      if (jacobians[p] != nullptr) std::fill(jacobians[p], jacobians[p] + parameter_block_sizes()[p], 0.0);
    for (const EntryPlace& place : places_)
      if (jacobians[place.parameter] != nullptr) jacobians[place.parameter][place.column] = slope * entry(place.entry);
  }

  const EvaluationCache& cache_;
  const Multipliers& multipliers_;
  int row_;
  std::vector<EntryPlace> places_;
  ConstraintSide side_;
  int index_;  ///< into Multipliers::values; −1 for an objective residual
};

/// The penalty of one side of a variable bound, √ρ max(0, c + μ/ρ) with
/// c = x_j − x_u or x_l − x_j, on the element that holds x_j.
class BoundResidual : public ceres::CostFunction {
 public:
  BoundResidual(const Multipliers& multipliers, const ConstraintSide& side, int index, int block_size, int column)
      : multipliers_(multipliers), side_(side), index_(index), column_(column) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(block_size);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double rho = multipliers_.penalty;
    const double shifted =
        side_.value(parameters[0][column_]) + multipliers_.values[static_cast<std::size_t>(index_)] / rho;
    const double value = std::max(0.0, shifted);
    residuals[0] = std::sqrt(rho) * value;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      std::fill(jacobians[0], jacobians[0] + parameter_block_sizes()[0], 0.0);
      jacobians[0][column_] = value > 0.0 ? side_.sign() * std::sqrt(rho) : 0.0;
    }
    return true;
  }

 private:
  const Multipliers& multipliers_;
  ConstraintSide side_;  ///< row: the variable's index in x
  int index_;
  int column_;
};

/// Everything one run needs: the Ceres problem whose parameter blocks are the
/// elements of the Problem's variable blocks (Problem::variableElements).
/// Fixed scalars (x_l == x_u) keep their value: a subset manifold holds them
/// in a block with free ones, and a row on fixed scalars only is constant and
/// left out.
class SoftConstraintProblem {
 public:
  SoftConstraintProblem(const Problem& problem, std::vector<double>& x, Stopwatch& stopwatch,
                        EvaluationFailure& failure)
      : problem_(problem), x_(x), stopwatch_(stopwatch), failure_(failure), cache_(problem, x, stopwatch, failure),
        ceres_problem_(problemOptions(&cache_)) {
    const int n = problem.variableCount();
    const std::vector<VariableRange>& blocks = problem.variableElements();
    free_.resize(static_cast<std::size_t>(n));
    block_of_.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
      free_[static_cast<std::size_t>(j)] = problem.variableLower()[j] < problem.variableUpper()[j];
      block_of_[static_cast<std::size_t>(j)] = static_cast<int>(problem.variableElementOf(j));
    }

    const SparsityPattern& objective = problem.residualJacobianPattern();
    const std::vector<int> objective_starts = rowStarts(objective, problem.residualCount());
    for (int row = 0; row < problem.residualCount(); ++row) {
      RowTerm term = rowTerm(objective, objective_starts, row);
      if (term.blocks.empty()) continue;
      const std::vector<double*> parameters = parameterBlocks(term);
      ceres_problem_.AddResidualBlock(new TermResidual(cache_, multipliers_, row, std::move(term), blocks), nullptr,
                                      parameters);
    }

    const SparsityPattern& jacobian = problem.jacobianPattern();
    const std::vector<int> starts = rowStarts(jacobian, problem.constraintCount());
    const ConstraintRows rows = splitConstraintRows(problem);
    for (const std::vector<ConstraintSide>* sides : {&rows.equalities, &rows.inequalities}) {
      for (const ConstraintSide& side : *sides) {
        RowTerm term = rowTerm(jacobian, starts, side.row);
        if (term.blocks.empty()) continue;
        const std::vector<double*> parameters = parameterBlocks(term);
        const int index = static_cast<int>(terms_.size());
        terms_.push_back(side);
        ceres_problem_.AddResidualBlock(new TermResidual(cache_, multipliers_, side, index, std::move(term), blocks),
                                        nullptr, parameters);
      }
    }

    for (const VariableRange& block : blocks) {
      double* values = &x_[static_cast<std::size_t>(block.offset)];
      if (!ceres_problem_.HasParameterBlock(values)) continue;
      std::vector<int> fixed;
      for (int k = 0; k < block.size; ++k) {
        const int j = block.offset + k;
        if (!free_[static_cast<std::size_t>(j)]) {
          fixed.push_back(k);
          continue;
        }
        {
          // A bound is a penalized side like a row's: Ceres' own bounds
          // project the Levenberg–Marquardt step, which then ignores the
          // bound and crawls along it when it is active (a duration at its
          // least value: 3000 steps without converging).
          using Kind = ConstraintSide::Kind;
          for (const ConstraintSide& side : {ConstraintSide{Kind::kUpper, j, problem.variableUpper()[j]},
                                             ConstraintSide{Kind::kLower, j, problem.variableLower()[j]}}) {
            if (!std::isfinite(side.bound)) continue;
            const int index = static_cast<int>(terms_.size() + bound_terms_.size());
            bound_terms_.push_back({index, side});
            ceres_problem_.AddResidualBlock(new BoundResidual(multipliers_, side, index, block.size, k), nullptr,
                                            values);
          }
        }
      }
      if (!fixed.empty()) ceres_problem_.SetManifold(values, new ceres::SubsetManifold(block.size, fixed));
    }
    multipliers_.values.assign(terms_.size() + bound_terms_.size(), 0.0);
  }

  ceres::Problem& ceres() { return ceres_problem_; }
  Multipliers& multipliers() { return multipliers_; }

  /// λ ← λ + ρ c for an equality, μ ← max(0, μ + ρ c) for an inequality side,
  /// at the current x; false if g could not be evaluated there.
  bool updateMultipliers() {
    std::vector<double> g(static_cast<std::size_t>(problem_.constraintCount()));
    if (!failure_.record(stopwatch_.time([&] { return problem_.constraints(x_.data(), g.data()); }))) return false;
    const double rho = multipliers_.penalty;
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      const ConstraintSide& side = terms_[k];
      const double step = rho * side.value(g[static_cast<std::size_t>(side.row)]);
      double& multiplier = multipliers_.values[k];
      multiplier = side.kind == ConstraintSide::Kind::kEquality ? multiplier + step : std::max(0.0, multiplier + step);
    }
    for (const auto& [index, side] : bound_terms_) {
      double& multiplier = multipliers_.values[static_cast<std::size_t>(index)];
      multiplier = std::max(0.0, multiplier + rho * side.value(x_[static_cast<std::size_t>(side.row)]));
    }
    return true;
  }

 private:
  static ceres::Problem::Options problemOptions(ceres::EvaluationCallback* callback) {
    ceres::Problem::Options options;
    options.evaluation_callback = callback;
    return options;
  }

  /// The blocks `row` of `pattern` touches through free scalars, and where its entries go.
  RowTerm rowTerm(const SparsityPattern& pattern, const std::vector<int>& starts, int row) const {
    RowTerm term;
    const std::vector<VariableRange>& blocks = problem_.variableElements();
    for (int k = starts[static_cast<std::size_t>(row)]; k < starts[static_cast<std::size_t>(row) + 1]; ++k) {
      const int col = pattern.cols[static_cast<std::size_t>(k)];
      if (!free_[static_cast<std::size_t>(col)]) continue;
      const int block = block_of_[static_cast<std::size_t>(col)];
      // Columns are sorted, so a row meets each block in one run.
      if (term.blocks.empty() || term.blocks.back() != block) term.blocks.push_back(block);
      term.places.push_back({k, static_cast<int>(term.blocks.size()) - 1,
                             col - blocks[static_cast<std::size_t>(block)].offset});
    }
    return term;
  }

  /// Where Ceres reads and writes each block of `term`: its values in x.
  std::vector<double*> parameterBlocks(const RowTerm& term) {
    std::vector<double*> parameters;
    for (int b : term.blocks) {
      const VariableRange& block = problem_.variableElements()[static_cast<std::size_t>(b)];
      parameters.push_back(&x_[static_cast<std::size_t>(block.offset)]);
    }
    return parameters;
  }

  const Problem& problem_;
  std::vector<double>& x_;
  Stopwatch& stopwatch_;
  EvaluationFailure& failure_;
  std::vector<bool> free_;
  std::vector<int> block_of_;  ///< per scalar of x: its element
  EvaluationCache cache_;
  Multipliers multipliers_;
  std::vector<std::pair<int, ConstraintSide>> bound_terms_;
  std::vector<ConstraintSide> terms_;  ///< the constraint sides with a residual block, by multiplier index
  ceres::Problem ceres_problem_;
};

ceres::Solver::Options innerOptions() {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Ceres stores a residual's Jacobian dense over every parameter block it
  // touches; with the problem's elements (3-vectors) as blocks a dynamics row
  // touches three of them, so the fixed block structure stays sparse and is
  // analysed once (dynamic sparsity re-analyses at every iteration: 2.7x
  // slower on the trot).
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else {
    options.linear_solver_type = ceres::CGNR;
  }
  options.function_tolerance = kInnerFunctionTolerance;
  options.gradient_tolerance = kInnerGradientTolerance;
  options.parameter_tolerance = kInnerParameterTolerance;
  options.num_threads = kThreads;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

std::string describe(int outer, double penalty, const std::string& ending, const ceres::Solver::Summary& inner) {
  char text[160];
  std::snprintf(text, sizeof text, "Ceres augmented Lagrangian: %s after %d outer iterations (penalty %.1e); ",
                ending.c_str(), outer, penalty);
  return text + ("last inner solve: " + inner.message);
}

}  // namespace

SolverResult CeresSoftConstraintSolver::solveAt(const Problem& problem, const SolverOptions& options, const Eigen::VectorXd& guess) const {
  Stopwatch stopwatch;
  if (const std::string invalid = options.validate(); !invalid.empty())
    return refuseSolve(name(), problem, options, stopwatch, invalid);
  ProgressPrinter progress(options, name());
  EvaluationFailure failure;

  // x0 inside the bounds (Ceres requires it); fixed scalars at their value.
  const Eigen::VectorXd x0 =
      guess.cwiseMax(problem.variableLower()).cwiseMin(problem.variableUpper());
  std::vector<double> x(x0.data(), x0.data() + x0.size());
  SoftConstraintProblem soft(problem, x, stopwatch, failure);
  const bool two_sided = hasTwoSidedBound(problem);
  if (two_sided) soft.multipliers().penalty = kTwoSidedInitialPenalty;
  const double target_violation = two_sided ? kTwoSidedViolationShare * options.tolerance : options.tolerance;
  ceres::Solver::Options inner_options = innerOptions();
  StopOnFailure stop_on_failure(failure);
  inner_options.callbacks.push_back(&stop_on_failure);
  const double ceres_time_cap = inner_options.max_solver_time_in_seconds;  // Ceres' own "no limit"

  SolverStatus backend_status = SolverStatus::kError;
  std::string ending = "stopped";
  ceres::Solver::Summary inner;
  double violation = problem.maxViolation(x.data());
  double previous_violation = violation;
  int outer = 0;
  int iterations = 0;
  while (true) {
    const int budget = options.max_iterations - iterations;
    const double time_left = options.time_limit - stopwatch.seconds();
    if (budget <= 0 || time_left <= 0.0) {
      backend_status = budget <= 0 ? SolverStatus::kMaxIterations : SolverStatus::kTimeLimit;
      ending = budget <= 0 ? "iteration budget spent" : "wall-time limit reached";
      break;
    }
    inner_options.max_num_iterations = budget;
    inner_options.max_solver_time_in_seconds = std::min(time_left, ceres_time_cap);
    ceres::Solve(inner_options, &soft.ceres(), &inner);
    ++outer;
    // summary.iterations holds iteration 0 (the start point) and one entry per step.
    iterations += std::max(static_cast<int>(inner.iterations.size()) - 1, 0);
    violation = problem.maxViolation(x.data());
    progress.iteration({iterations, problem.objective(x.data()), violation, std::numeric_limits<double>::quiet_NaN(),
                        stopwatch.seconds()});

    if (failure.failed() || inner.termination_type == ceres::FAILURE ||
        inner.termination_type == ceres::USER_FAILURE) {
      backend_status = SolverStatus::kError;
      ending = "inner solve failed";
      break;
    }
    if (inner.termination_type != ceres::CONVERGENCE) {
      // NO_CONVERGENCE: Ceres ran out of the iterations or the time it was given.
      const bool spent = iterations >= options.max_iterations;
      backend_status = spent ? SolverStatus::kMaxIterations : SolverStatus::kTimeLimit;
      ending = spent ? "iteration budget spent" : "wall-time limit reached";
      break;
    }
    if (violation <= target_violation) {
      backend_status = SolverStatus::kConverged;
      ending = "violation within the tolerance";
      break;
    }
    const bool stalled = violation > kRequiredDecrease * previous_violation;
    if (outer >= kMaxOuterIterations || (stalled && soft.multipliers().penalty >= kMaxPenalty)) {
      // Short of the target but within the tolerance is still converged.
      const bool close = violation <= std::max(options.tolerance, kAcceptableViolation);
      backend_status = violation <= options.tolerance ? SolverStatus::kConverged
                       : close                         ? SolverStatus::kAcceptable
                                                       : SolverStatus::kInfeasible;
      ending = outer >= kMaxOuterIterations ? "outer-iteration limit reached" : "penalty at its limit";
      break;
    }
    if (!soft.updateMultipliers()) {
      backend_status = SolverStatus::kError;
      ending = "multiplier update failed";
      break;
    }
    if (stalled) soft.multipliers().penalty = std::min(kPenaltyGrowth * soft.multipliers().penalty, kMaxPenalty);
    previous_violation = violation;
  }

  return finishSolve(name(), problem, options, stopwatch, failure,
                     {backend_status, describe(outer, soft.multipliers().penalty, ending, inner), iterations,
                      Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()))});
}

}  // namespace kleg
