#pragma once
/// Ceres (Levenberg–Marquardt on a sparse least-squares problem) on the
/// soft-constraint form of the NLP, made exact by an augmented Lagrangian:
///
///   min_x ½‖r(x)‖² + Σ_eq ½ρ (g_r − b_r + λ_r/ρ)² + Σ_sides ½ρ max(0, c_s + μ_s/ρ)²
///
/// with r the objective residuals and c_s ≤ 0 each finite side of an
/// inequality row (g_r − g_u, g_l − g_r) or of a variable bound (x_j − x_u,
/// x_l − x_j): a bound is penalized like a row, not kept by Ceres' bounds,
/// whose projected steps crawl along an active bound. Between
/// inner solves the multipliers move, λ ← λ + ρ(g − b), μ ← max(0, μ + ρ c), and
/// ρ grows when the violation stalls, until the unscaled violation meets the
/// tolerance. Ceres' parameter blocks are the elements of the Problem's
/// variable blocks (c_i, l_i, k_i, F_λ,i, S_λ,p: 3-vectors); each residual
/// depends on the elements that hold its row's variables. Ceres itself
/// stays in the .cpp.

#include "kleg/solvers/primal_start_solver.h"

namespace kleg {

class CeresSoftConstraintSolver : public PrimalStartSolver {
 public:
  std::string name() const override { return "ceres"; }

 protected:
  /// `iterations` is the total number of inner Levenberg–Marquardt steps
  /// (accepted or not) over all outer iterations, and `max_iterations`
  /// bounds that total. `converged`: the last inner solve converged and the
  /// violation is within the tolerance; `acceptable`: the inner solve
  /// converged but the outer loop ended (penalty or outer-iteration limit)
  /// with the violation above the tolerance yet within
  /// max(tolerance, kAcceptableViolation); beyond that `infeasible`.
  SolverResult solveAt(const Problem& problem, const SolverOptions& options,
                       const Eigen::VectorXd& guess) const override;

 private:
  static constexpr double kAcceptableViolation = 1e-5;  ///< constraint units
};

}  // namespace kleg
