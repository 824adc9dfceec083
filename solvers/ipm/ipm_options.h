#pragma once
/// The tuning of kleg-ipm: every number of the method, named after Ipopt's
/// option where Ipopt has one (docs/solvers.md tabulates them with Ipopt's
/// defaults). A scenario sets them as `solver.ipm.<key>`.

#include <limits>
#include <string>
#include <vector>

namespace kleg {

struct IpmOptions {
  // The start.
  double bound_push = 1e-2;                  ///< κ₁: least push inside a bound, relative to max(1, |bound|)
  double bound_frac = 1e-2;                  ///< κ₂: least push inside two bounds, relative to their distance
  double mu_init = 1e-2;                     ///< μ₀ of a start that brings no barrier
  /// κ₁ of a start that brings a solve's multipliers (Ipopt's
  /// warm_start_bound_push). A replanning tick's start is the last solve's,
  /// all but optimal, and pushed 1 cm off its active bounds it is not: the
  /// loop sets 1e-4 (replan/replanner.cpp). A plan's start from another
  /// problem's solution (solver.warm_start: drawn) keeps bound_push.
  double warm_start_bound_push = 1e-2;
  double warm_start_mult_bound_push = 1e-3;  ///< a start's bound multiplier is at least this share of μ/gap

  // The barrier.
  double mu_min_fact = 0.1;                     ///< μ never falls below this times solver.tolerance
  double barrier_tol_factor = 10.0;             ///< κ_ε: μ falls once the barrier problem's error is within κ_ε μ
  double mu_linear_decrease_factor = 0.2;       ///< κ_μ
  double mu_superlinear_decrease_power = 1.5;   ///< θ_μ
  double tau_min = 0.99;                        ///< fraction to the boundary τ = max(tau_min, 1 − μ)
  double kappa_sigma = 1e10;                    ///< κ_Σ: bound multipliers stay within this of μ/gap
  double predictor_feasibility_factor = 30.0;   ///< Mehrotra's predictor acts once the violation is within this × μ̄
  double predictor_sigma_power = 3.0;           ///< σ = (μ̄_aff / μ̄)^this

  // Gondzio's centrality correctors of the predictor–corrector step (centrality_correctors.h).
  int max_centrality_correctors = 1;       ///< K: at most this many correctors per step; 0: none
  double centrality_step_increase = 0.1;   ///< δ_α: the trial step is min(1, α + δ_α)
  double centrality_beta_min = 0.1;        ///< β_min: products below β_min μ are raised to it
  double centrality_beta_max = 10.0;       ///< β_max: products above β_max μ are lowered to it
  double centrality_acceptance = 0.1;      ///< γ: a corrector is kept when its fraction gains γ of what the trial asked
  double centrality_threshold = 0.9;       ///< a step whose fractions to the boundary are both at least this tries none (1: every cut step tries)

  // The filter line search.
  double theta_max_fact = 1e4;   ///< θ_max = this × max(1, θ₀)
  double theta_min_fact = 1e-4;  ///< θ_min = this × max(1, θ₀): the switching condition's reach
  double gamma_theta = 1e-5;     ///< γ_θ: the filter's margin on θ
  double gamma_phi = 1e-8;       ///< γ_φ: the filter's margin on φ
  double eta_phi = 1e-4;         ///< η_φ: Armijo's factor on φ
  double delta = 1.0;            ///< δ of the switching condition
  double s_phi = 2.3;            ///< s_φ of the switching condition
  double s_theta = 1.1;          ///< s_θ of the switching condition
  double alpha_min_frac = 0.05;  ///< α_min is this share of the step where the conditions can hold
  double alpha_red_factor = 0.5; ///< backtracking: α ← this × α
  int max_soc = 4;               ///< second-order corrections of a rejected full step
  double kappa_soc = 0.99;       ///< corrections go on while θ falls to this share
  double tiny_step_tol = 10.0 * std::numeric_limits<double>::epsilon();  ///< |Δx| below this × (1 + |x|) is taken whole

  // Inertia correction: δ_w on the Hessian's diagonal.
  double first_hessian_perturbation = 1e-4;  ///< the first δ_w tried
  double min_hessian_perturbation = 1e-20;   ///< the least δ_w tried after a previous one
  double max_hessian_perturbation = 1e40;    ///< no δ_w this large is tried: the solve gives up
  double perturb_inc_fact_first = 100.0;     ///< δ_w ← this × δ_w while none has worked yet
  double perturb_inc_fact = 8.0;             ///< δ_w ← this × δ_w after one has
  double perturb_dec_fact = 1.0 / 3.0;       ///< the search starts at this × the last δ_w

  // The linear systems.
  double jacobian_regularization_value = 1e-9;  ///< the rows' dual regularization, refined away
  int max_refinement_steps = 8;                 ///< iterative refinement against the unregularized system
  double residual_ratio_max = 1e-8;             ///< refinement stops at this residual relative to the right-hand side
  double residual_improvement_factor = 0.5;     ///< a refinement that leaves more than this share of the residual ends it

  // Feasibility restoration (restoration.h).
  double required_infeasibility_reduction = 0.9;  ///< restored once the filter takes θ at most this share of the start's
  int max_restoration_iterations = 200;           ///< iterations of one restoration
  double resto_penalty_parameter = 1000.0;        ///< ρ on the elastic variables' sum
  double resto_proximity_weight = 1.0;            ///< ζ = this × √μ on the proximity term
  double bound_mult_reset_threshold = 1000.0;     ///< bound multipliers above this after restoration are reset to 1

  // The end.
  double acceptable_tol = 1e-6;  ///< a stall with the rows met to rounding is `acceptable` within this error
  double s_max = 100.0;          ///< s_max of the scaled optimality error

  /// One option by name: a real or an integer field.
  struct Field {
    const char* name;
    double IpmOptions::*real;
    int IpmOptions::*integer;
  };
  /// Every option, in the order above.
  static const std::vector<Field>& fields();
  /// The field named `key`, or null.
  static const Field* find(const std::string& key);
  double get(const Field& field) const;
  /// Sets a field; "" or why not ("must be an integer").
  std::string set(const Field& field, double value);

  /// "" when the options can be used; else the first bad one and why, as
  /// "tau_min: must be in (0, 1)".
  std::string validate() const;
};

}  // namespace kleg
