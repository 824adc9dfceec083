#pragma once
/// What each iteration of kleg-ipm did: its barrier and Mehrotra's
/// centering, the regularization of its Newton matrix, the step it took
/// and how far the bounds let it go, and whether it was a corrected step or
/// one of feasibility restoration. Kept only when a trace is asked for
/// (InteriorPoint::keepTrace), for the method's tests and for diagnosis.

#include <limits>
#include <vector>

namespace kleg {

struct IterationRecord {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  int iteration = 0;                ///< the count before the step
  bool restoration = false;         ///< a step of feasibility restoration
  double mu_before = kNone;         ///< μ after the monotone update, before the predictor
  double mu = kNone;                ///< the barrier of the step taken
  double mean_complementarity = kNone;  ///< μ̄ at the iterate
  double mean_affine = kNone;       ///< μ̄ after the affine-scaling step; none: no predictor
  double sigma = kNone;             ///< (μ̄_aff / μ̄)^p; none: the plain step
  double alpha = 0.0;               ///< the primal step length taken
  bool second_order_correction = false;  ///< the step accepted was a corrected one
  double theta = kNone;             ///< θ after the step
  double hessian_perturbation = kNone;  ///< the most the factorization the step came from added to a diagonal entry
  double alpha_max = kNone;         ///< the fraction to the boundary of the step; none: a tiny step, taken whole
  int centrality_correctors = 0;    ///< the centrality correctors kept in the step (centrality_correctors.h)
  double alpha_dual = kNone;        ///< the bound multipliers' step length taken
};

using IterationTrace = std::vector<IterationRecord>;

}  // namespace kleg
