#pragma once
/// Feasibility restoration of kleg-ipm (Wächter & Biegler 2006, §3.3;
/// Ipopt's MinC_1NrmRestorationPhase and RestoIpoptNLP): where the filter
/// line search fails, an interior point solve of its own on
///
///   min ρ Σ (p + n) + (ζ/2) ‖D_R (x − x_R)‖²
///   s.t. c(x, s) − p + n = 0,  p, n ≥ 0,  the bounds of x and s,
///
/// from the point x_R where the search failed (D_R = min(1, 1/|x_R|),
/// ζ = resto_proximity_weight √μ), with its own barrier, filter and
/// line search. Each row gets its own elastic pair, which the Newton
/// system eliminates row by row (newton_system.h): the fronts are those of
/// the problem. It ends once the method's filter takes a point whose
/// violation is at most required_infeasibility_reduction of the start's,
/// and reports the problem locally infeasible when it converges (its own
/// optimality error within the larger of the tolerance and acceptable_tol)
/// without such a point.

#include <Eigen/Core>
#include <array>

#include "kleg/solvers/ipm/filter.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/iterate.h"
#include "kleg/solvers/ipm/newton_system.h"

namespace kleg {

class InteriorPoint;

class RestorationPhase {
 public:
  /// How a restoration ended: a point handed back to the filter line
  /// search, no such point (converged to a point of local infeasibility,
  /// or a failed evaluation or step), or at a limit.
  enum class End { kRestored, kStuck, kIterationLimit, kTimeLimit };

  /// The workspace for `method`, sized for n variables and m rows.
  RestorationPhase(InteriorPoint& method, const IpmOptions& options, int n, int m);
  RestorationPhase(const RestorationPhase&) = delete;
  RestorationPhase& operator=(const RestorationPhase&) = delete;

  /// One restoration from the method's iterate; each of its iterations
  /// counts against max_iterations. Restored, the method's iterate is the
  /// point found, with its bound multipliers moved as by one Newton step
  /// and its row multipliers zero; otherwise it is the point restoration
  /// ended at, its multipliers those it had.
  End run();

 private:
  End iterate();
  /// Moves the method's iterate to the point (x, s) with its values.
  void leaveAt();
  /// The restoration's errors at its barrier μ: dual, primal, complementarity, scaled.
  double optimalityError(double mu) const;
  /// p and n where c − p + n = 0 and the barrier's stationarity in p and n
  /// hold for the row residuals c (Ipopt's closed form), z_p = μ/p, z_n = μ/n.
  void initialize();
  /// ρ Σ (p + n) + (ζ/2) ‖D_R (x − x_R)‖² at (x, p, n).
  double objective(const Eigen::VectorXd& x, const Eigen::VectorXd& p, const Eigen::VectorXd& n) const;
  /// The barrier objective φ_R at (x, s, p, n).
  double barrierObjective(const Eigen::VectorXd& x, const Eigen::VectorXd& s, const Eigen::VectorXd& p,
                          const Eigen::VectorXd& n) const;
  /// The restoration's θ_R, the 1-norm of c(x, s) − p + n, its residuals to `cr`.
  double elasticViolation(const Eigen::VectorXd& c, const Eigen::VectorXd& p, const Eigen::VectorXd& n,
                          Eigen::VectorXd& cr) const;
  /// The Newton step at the barrier μ, the elastic pair's part included;
  /// false when no regularization gives the matrix its inertia.
  bool computeStep();
  /// The fraction to the boundary of the primal step, and of the dual one.
  double primalFraction() const;
  double dualFraction() const;
  /// The filter line search on (θ_R, φ_R); false when the step fell below α_min.
  bool lineSearch(double& alpha_taken);
  /// Moves by α (primal) and the dual fraction to the boundary.
  void accept(double alpha);
  /// The method's filter takes the point, with θ reduced enough.
  bool restored() const;
  /// Hands the point back to the method: x, s and their values, the bound
  /// multipliers moved, the row multipliers zero.
  void handBack();
  void updateBarrier();
  /// The per-row vectors of the elastic pair.
  std::array<Eigen::VectorXd*, 16> rowVectors();
  /// Zeroes the workspace the first time restoration starts in a solve.
  void zeroOnFirstEntry();

  InteriorPoint& method_;
  IpmOptions options_;  // the method's, with restoration's θ_max
  Filter filter_;
  const int variables_, rows_;
  double rho_ = 0.0, mu_ = 0.0, tau_ = 0.0, zeta_ = 0.0;
  // Where it started: the method's θ, largest residual and barrier objective.
  double theta_start_ = 0.0, worst_start_ = 0.0, phi_start_ = 0.0;
  Iterate point_, trial_;  // x, s, the rows' y, the bounds' z; g, c(x, s) of the problem
  Step step_;
  Eigen::VectorXd p_, n_, zp_, zn_;          // the elastic pair and its multipliers, per row
  Eigen::VectorXd dp_, dn_, dzp_, dzn_;      // their step
  Eigen::VectorXd trial_p_, trial_n_;
  Eigen::VectorXd cr_, trial_cr_;            // c(x, s) − p + n
  Eigen::VectorXd sigma_p_, sigma_n_, dual_p_, dual_n_;
  Eigen::VectorXd xr_, dr_;                  // x_R and D_R
  PerBound no_cross_;                        // zero: no predictor–corrector here
  double theta_r_ = 0.0, phi_r_ = 0.0;        // θ_R and φ_R at the point
  Feasibility feasibility_;                  // of the problem's rows at the point
  double phi_ = 0.0;                         // the method's barrier objective at the point
  double alpha_max_ = 0.0;                   // the last line search's fraction to the boundary
  bool zeroed_ = false;                      // the workspace, once restoration is first entered
};

}  // namespace kleg
