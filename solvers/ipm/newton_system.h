#pragma once
/// The primal-dual Newton system of kleg-ipm (Ipopt's PDSystemSolver and
/// PDPerturbationHandler, HPIPM's ocp_qp_ipm kkt): Σ of the bounds, the
/// condensation of
///
///   [H + Σ_x + δ_w I, Jᵀ; J, −D] (Δx, Δy) = (r_x, r_c),  D = (Σ_s + δ_w)⁻¹ on inequality rows,
///
/// to M = H + Σ_x + δ_w I + Jᵀ W J over StagedKkt (W = (D + δ_c)⁻¹, δ_c the
/// dual regularization), the inertia correction by δ_w, iterative
/// refinement against the unregularized system, and the recovery of the
/// full step (Δx, Δs, Δy, Δz, Δv) from the reduced solve. The diagonal
/// columns (diagonal_columns.h) are condensed into their rows' D before M
/// is formed and recovered from Δy after each solve.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/core/solve/linear_algebra_count.h"
#include "kleg/solvers/ipm/bounds.h"
#include "kleg/solvers/ipm/derivatives.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/iterate.h"
#include "kleg/solvers/ipm/staged_kkt.h"

namespace kleg {

/// Feasibility restoration's problem (restoration.h) in the Newton system:
/// the proximity term (ζ/2) ‖D_R (x − x_R)‖² takes the place of f (the
/// Hessian is the rows' alone, evaluated by the caller), and the elastic
/// pair p, n ≥ 0 of every row, c(x, s) − p + n = 0, is eliminated row by
/// row into the row's dual diagonal, D += (Σ_p + δ_w)⁻¹ + (Σ_n + δ_w)⁻¹:
/// the fronts stay those of the problem.
struct RestorationTerms {
  const Eigen::VectorXd& reference;  ///< x_R
  const Eigen::VectorXd& scaling;    ///< D_R
  double zeta;                       ///< ζ
  const Eigen::VectorXd& sigma_p;    ///< Σ_p = z_p / p per row (0 on free rows)
  const Eigen::VectorXd& sigma_n;    ///< Σ_n = z_n / n per row
  const Eigen::VectorXd& dual_p;     ///< p's dual residual ρ − y − μ/p at the step's μ
  const Eigen::VectorXd& dual_n;     ///< n's dual residual ρ + y − μ/n at the step's μ
};

/// What a step is computed for.
struct StepTarget {
  double mu;                             ///< the barrier; 0 for the affine-scaling predictor
  const Eigen::VectorXd& c;              ///< the rows' residuals: c(x, s) or a second-order correction's
  const PerBound& cross;                 ///< Mehrotra's terms, taken off μ (zero but in the corrector)
  const RestorationTerms* restoration = nullptr;  ///< restoration: its terms instead of ∇f
  bool refine = true;                    ///< false: the regularized solve is enough (the predictor)
};

class NewtonSystem {
 public:
  /// Sized for the Problem; useFactorization() gives it its StagedKkt.
  NewtonSystem(const Problem& problem, const std::vector<char>& fixed, const std::vector<RowKind>& kind,
               const Bounds& bounds, Derivatives& derivatives, const IpmOptions& options);
  /// Gives a borrowed StagedKkt back for the next solve of the same patterns.
  ~NewtonSystem();
  /// The StagedKkt for the Problem's patterns: `prepared` when it was made
  /// for them (the analysis a caller keeps of them, lent for this solve),
  /// else one borrowed from this thread's kept analyses (kkt_cache.h): the
  /// one kept from the last solve when it fits, else a new analysis.
  void useFactorization(const Problem& problem, StagedKkt* prepared);
  NewtonSystem(const NewtonSystem&) = delete;
  NewtonSystem& operator=(const NewtonSystem&) = delete;

  /// Σ at `point` and M factored with the smallest δ_w that gives it the
  /// right inertia (δ_w = 0 first, then Ipopt's search), with
  /// restoration's terms when given. Outside restoration δ goes first to
  /// the variables whose rows of H + Σ are not diagonally dominant alone,
  /// the slacks none. False when no δ_w below max_hessian_perturbation does.
  bool factor(const Iterate& point, const RestorationTerms* restoration);
  /// The step at `point` for `target`, from the last factorization.
  void computeStep(const Iterate& point, const StepTarget& target, Step& step);
  /// The order of J's entries kept with the StagedKkt useFactorization() gave.
  const JacobianOrder& jacobianOrder() const { return kkt_->jacobianOrder(); }
  /// The factorizations and solves so far, and their floating-point operations.
  const LinearAlgebraCount& count() const { return count_; }
  /// δ_w of the last factorization's slacks and elastic pairs (0 unless
  /// every variable was perturbed alike: in restoration, or after the local search failed).
  double hessianPerturbation() const { return delta_w_; }
  /// The most the last factorization added to a variable's diagonal.
  double largestShift() const { return largest_shift_; }

 private:
  /// Per variable, what its row of H + Σ lacks to be diagonally dominant, into deficit_.
  void dominanceDeficits(const std::vector<double>& hessian);
  /// Which variables the inertia correction perturbs.
  enum class PerturbationScope {
    kDeficientRows,  ///< those whose rows of H + Σ lack diagonal dominance; the slacks none
    kEveryVariable,  ///< every variable and slack alike (Ipopt's)
  };
  /// Ipopt's search for δ over `scope`, up to `ceiling`. False when no δ
  /// below the ceiling gives M its inertia.
  bool search(PerturbationScope scope, const std::vector<double>& hessian, const double* jacobian, const RestorationTerms* restoration,
              double ceiling);
  /// kkt_->factor(), counted.
  bool factorCounted(const double* hessian, const double* jacobian);
  /// The row weights and D for the regularization δ (and restoration's
  /// elastic pair, when given).
  void weighRow(int r, double delta, const RestorationTerms* restoration);
  /// The weights of the diagonal columns' rows with their columns condensed,
  /// W_r = (D_r + Σ_j J_rj² / d_j + δ_c)⁻¹, at the diagonal d of this attempt.
  void condenseDiagonalColumns();
  /// Solves the reduced system for (a, b), refining unless `refine` is
  /// false; results in (u, v), J u left in jdx_.
  void solveReduced(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& u, Eigen::VectorXd& v,
                    bool refine);
  /// One solve with the regularized factorization; J su goes to jsu.
  void regularizedSolve(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& u, Eigen::VectorXd& v,
                        Eigen::VectorXd& ju);
  /// The residual of (u, v) in the unregularized system for (a, b), left in
  /// (res_x_, res_c_); its largest entry.
  double residualNorm(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& u,
                      const Eigen::VectorXd& v);

  const int n_, m_;
  const std::vector<char>& fixed_;
  const std::vector<RowKind>& kind_;
  const Bounds& bounds_;
  Derivatives& derivatives_;
  const IpmOptions& options_;
  const SparsityPattern& hessian_pattern_;  // the Problem's, which outlives the solve
  StagedKkt* kkt_ = nullptr;            // prepared_ or borrowed_
  const std::vector<DiagonalColumn>* diagonal_columns_ = nullptr;  // kkt_'s, left out of its fronts
  std::unique_ptr<StagedKkt> borrowed_;  // null when the caller lent its own

  Eigen::VectorXd sigma_x_, sigma_s_;  // Σ of the variables' and the slacks' bounds
  Eigen::VectorXd diag_, weight_;      // M's diagonal and row weights W
  Eigen::VectorXd deficit_;            // what each row of H + Σ lacks to be diagonally dominant
  Eigen::VectorXd dtrue_;              // D, the unregularized dual diagonal
  Eigen::VectorXd rx_, rs_, rc_;       // right-hand sides
  Eigen::VectorXd cond_, jdx_, res_x_, res_c_, corr_x_, corr_y_, corr_c_;
  Eigen::VectorXd condensed_d_, condensed_b_;  // the rows' D and right-hand side with the diagonal columns condensed
  double delta_w_ = 0.0, delta_w_last_ = 0.0, largest_shift_ = 0.0, deficit_max_ = 0.0;
  LinearAlgebraCount count_;
};

}  // namespace kleg
