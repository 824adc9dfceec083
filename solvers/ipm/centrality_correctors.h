#pragma once
/// Gondzio's multiple centrality correctors (Gondzio 1996, "Multiple
/// centrality corrections in a primal-dual method for linear programming";
/// Colombo & Gondzio 2008 for nonlinear programs), on top of Mehrotra's
/// predictor–corrector step: a few complementarity pairs far from the
/// others cut the fraction to the boundary, and one more solve with the
/// factorization at hand pulls them back towards the barrier.
///
/// For the step's fractions to the boundary α_p and α_d, take the larger
/// trial steps α̃ = min(1, α + δ_α) and the products w_i = (gap_i + α̃_p
/// Δgap_i)(z_i + α̃_d Δz_i) there. Each w_i outside [β_min μ, β_max μ] is
/// projected into it, t_i, and the step is solved again with t_i − w_i
/// (at least −β_max μ) added to the right-hand side of its complementarity
/// row: a corrector changes the target of z gap = μ alone, so the rows and
/// the dual residual are still met by the new step. It is kept when its
/// smaller fraction to the boundary grows by at least γ of what the trial
/// asked, γ (min(α̃_p, α̃_d) − min(α_p, α_d)), and at most
/// max_centrality_correctors are tried. A step whose fractions are both at
/// least centrality_threshold (0.9) tries none: a step taken whole stays
/// what it was, and one cut by a few per cent is not worth a solve.

#include <Eigen/Core>

#include "kleg/solvers/ipm/bounds.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/iterate.h"
#include "kleg/solvers/ipm/newton_system.h"

namespace kleg {

/// The fractions to the boundary of a step: the longest primal and dual
/// steps, up to 1, that keep every gap and every bound multiplier above
/// 1 − τ of its value.
struct StepFractions {
  double primal = 1.0, dual = 1.0;
  double smaller() const { return primal < dual ? primal : dual; }
};
StepFractions fractionsToBoundary(const Bounds& bounds, const Iterate& point, const Step& step, double tau);

class CentralityCorrectors {
 public:
  /// The workspace for n variables and m rows, sized here when the options
  /// ask for correctors (none otherwise): a corrector allocates nothing.
  CentralityCorrectors(const IpmOptions& options, int n, int m);

  /// Improves `step`, computed at `point` for the barrier μ with Mehrotra's
  /// terms `cross`, by correctors; the rows' residuals are point.c. Returns
  /// the terms of the step it leaves (`cross` itself when it kept none),
  /// for the second-order corrections of the line search to use.
  /// `accepted` counts the correctors kept.
  const PerBound& improve(NewtonSystem& newton, const Bounds& bounds, const Iterate& point, double mu, double tau,
                          const PerBound& cross, Step& step, int& accepted);

 private:
  const IpmOptions& options_;
  PerBound kept_, trial_cross_;  // the terms of the step kept and of the one tried
  Step trial_;                   // the step tried
};

}  // namespace kleg
