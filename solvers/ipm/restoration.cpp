#include "kleg/solvers/ipm/restoration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "kleg/solvers/ipm/interior_point.h"

namespace kleg {

using Eigen::VectorXd;

namespace {

// Restoration's θ_max factor (Ipopt's resto.theta_max_fact): its own
// violation starts at zero, so its filter is all but unbounded in θ.
constexpr double kThetaMaxFactor = 1e8;

// The rows' multipliers of the method start restoration's within this share of ρ.
constexpr double kStartMultiplierShare = 0.5;

bool finite(double v) { return std::isfinite(v); }

/// The fraction to the boundary: α ≤ τ gap / −step for a step towards it.
void limitToBoundary(double tau, double gap, double step, double& alpha) {
  if (step < 0.0) alpha = std::min(alpha, -tau * gap / step);
}

/// The root v > 0 of v² − 2 a v − b = 0 for a = μ/(2ρ) − c/2, b = μ c/(2ρ):
/// the n (and, for −c, the p) with n − p = −c and ρ − μ/p = μ/n − ρ, the
/// elastic pair's centre (Ipopt's RestoIterateInitializer), without
/// cancellation where a < 0.
double elasticStart(double c, double mu, double rho) {
  const double a = mu / (2.0 * rho) - 0.5 * c, b = mu * c / (2.0 * rho);
  const double root = std::sqrt(a * a + b);
  return a >= 0.0 ? a + root : b / (root - a);
}

}  // namespace

RestorationPhase::RestorationPhase(InteriorPoint& method, const IpmOptions& options, int n, int m)
    : method_(method), options_(options), filter_(options_), variables_(n), rows_(m) {
  options_.theta_max_fact = kThetaMaxFactor;
  // Sized here, zeroed when first entered: most solves never enter, and
  // memory never written costs them no page.
  point_.allocate(n, m);
  trial_.allocate(n, m);
  step_.allocate(n, m);
  for (VectorXd* v : {&no_cross_.lower_x, &no_cross_.upper_x, &xr_, &dr_}) v->resize(n);
  for (VectorXd* v : rowVectors()) v->resize(m);
  for (VectorXd* v : {&no_cross_.lower_s, &no_cross_.upper_s}) v->resize(m);
  filter_.reserve(static_cast<std::size_t>(options.max_restoration_iterations) + 2);
}

std::array<VectorXd*, 16> RestorationPhase::rowVectors() {
  return {&p_, &n_, &zp_, &zn_, &dp_, &dn_, &dzp_, &dzn_, &trial_p_, &trial_n_, &cr_, &trial_cr_,
          &sigma_p_, &sigma_n_, &dual_p_, &dual_n_};
}

void RestorationPhase::zeroOnFirstEntry() {
  if (zeroed_) return;
  zeroed_ = true;
  point_.resize(variables_, rows_);
  trial_.resize(variables_, rows_);
  step_.resize(variables_, rows_);
  no_cross_.setZero(variables_, rows_);
  for (VectorXd* v : rowVectors()) v->setZero();
  for (VectorXd* v : {&xr_, &dr_}) v->setZero();
}

double RestorationPhase::objective(const VectorXd& x, const VectorXd& p, const VectorXd& n) const {
  double elastic = 0.0, proximity = 0.0;
  for (int r = 0; r < rows_; ++r)
    if (method_.kind_[r] != RowKind::kFree) elastic += p[r] + n[r];
  for (int j = 0; j < variables_; ++j) {
    if (method_.fixed_[j]) continue;
    const double d = dr_[j] * (x[j] - xr_[j]);
    proximity += d * d;
  }
  return rho_ * elastic + 0.5 * zeta_ * proximity;
}

double RestorationPhase::barrierObjective(const VectorXd& x, const VectorXd& s, const VectorXd& p,
                                          const VectorXd& n) const {
  double log_sum = method_.logBarrier(x, s);
  for (int r = 0; r < rows_; ++r)
    if (method_.kind_[r] != RowKind::kFree) log_sum += std::log(p[r]) + std::log(n[r]);
  return objective(x, p, n) - mu_ * log_sum;
}

double RestorationPhase::elasticViolation(const VectorXd& c, const VectorXd& p, const VectorXd& n,
                                          VectorXd& cr) const {
  double theta = 0.0;
  for (int r = 0; r < rows_; ++r) {
    cr[r] = method_.kind_[r] == RowKind::kFree ? 0.0 : c[r] - p[r] + n[r];
    theta += std::abs(cr[r]);
  }
  return theta;
}

double RestorationPhase::optimalityError(double mu) const {
  const Derivatives& d = method_.derivatives_;
  double dual = 0.0, complementarity = 0.0, multipliers = 0.0;
  int count = 0;
  const auto complement = [&](double gap, double z) {
    complementarity = std::max(complementarity, std::abs(gap * z - mu));
    multipliers += std::abs(z);
    ++count;
  };
  const auto bound = [&](const Bound& b) { complement(b.gap, point_.z(b)); };
  for (int j = 0; j < variables_; ++j) {
    if (method_.fixed_[j]) continue;
    const double proximity = zeta_ * dr_[j] * dr_[j] * (point_.x[j] - xr_[j]);
    dual = std::max(dual, std::abs(proximity + d.jty[j] - point_.zl[j] + point_.zu[j]));
    method_.bounds_.ofVariable(j, point_.x, bound);
  }
  double primal = 0.0;
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    const double y = point_.y[r];
    if (method_.kind_[r] == RowKind::kInequality) {
      dual = std::max(dual, std::abs(-y - point_.vl[r] + point_.vu[r]));
      method_.bounds_.ofRow(r, point_.s, bound);
    }
    dual = std::max({dual, std::abs(rho_ - y - zp_[r]), std::abs(rho_ + y - zn_[r])});
    complement(p_[r], zp_[r]);
    complement(n_[r], zn_[r]);
    multipliers += std::abs(y);
    primal = std::max(primal, std::abs(cr_[r]));
  }
  const double sd = std::max(options_.s_max, multipliers / std::max(1, count)) / options_.s_max;
  return std::max({dual / sd, primal, complementarity / sd});
}

void RestorationPhase::initialize() {
  zeroOnFirstEntry();
  const Iterate& start = method_.point_;
  rho_ = options_.resto_penalty_parameter;
  mu_ = std::max(method_.mu_, start.feasibility.worst);
  tau_ = std::max(options_.tau_min, 1.0 - mu_);
  zeta_ = options_.resto_proximity_weight * std::sqrt(mu_);
  point_.x = start.x, point_.s = start.s, point_.g = start.g, point_.c = start.c, point_.f = start.f;
  // The rows' multipliers start from the method's, within ±ρ/2: the elastic
  // pair's dual residuals ρ ∓ y stay at least ρ/2, and the rows' Hessian
  // has curvature from the first step (from y = 0 the first step of the
  // stairs with optimized swings is a linear program's, 10³–10⁴ long).
  for (int r = 0; r < rows_; ++r) point_.y[r] = std::clamp(start.y[r], -kStartMultiplierShare * rho_, kStartMultiplierShare * rho_);
  xr_ = start.x;
  for (int j = 0; j < variables_; ++j) dr_[j] = std::min(1.0, 1.0 / std::abs(start.x[j]));
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    n_[r] = elasticStart(start.c[r], mu_, rho_);
    p_[r] = elasticStart(-start.c[r], mu_, rho_);
    zp_[r] = mu_ / p_[r];
    zn_[r] = mu_ / n_[r];
  }
  // The bounds keep the method's multipliers, at most ρ.
  method_.bounds_.forEach(point_.x, point_.s, [&](const Bound& b) { point_.z(b) = std::min(rho_, start.z(b)); });
  theta_r_ = elasticViolation(point_.c, p_, n_, cr_);
  feasibility_ = start.feasibility;
  theta_start_ = start.feasibility.theta;
  worst_start_ = start.feasibility.worst;
  phi_start_ = start.f - method_.mu_ * method_.logBarrier(start.x, start.s);
  // The method's filter keeps out the point restoration starts from.
  method_.filter_.add(theta_start_, phi_start_);
  filter_.clear();
  filter_.setLimits(theta_r_);
}

void RestorationPhase::updateBarrier() {
  const double mu_min = method_.muMin();
  while (mu_ > mu_min && optimalityError(mu_) <= options_.barrier_tol_factor * mu_) {
    mu_ = std::max(mu_min, std::min(options_.mu_linear_decrease_factor * mu_,
                                    std::pow(mu_, options_.mu_superlinear_decrease_power)));
    tau_ = std::max(options_.tau_min, 1.0 - mu_);
    zeta_ = options_.resto_proximity_weight * std::sqrt(mu_);
    filter_.clear();
  }
}

bool RestorationPhase::computeStep() {
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    const double y = point_.y[r];
    sigma_p_[r] = zp_[r] / p_[r], sigma_n_[r] = zn_[r] / n_[r];
    dual_p_[r] = rho_ - y - mu_ / p_[r], dual_n_[r] = rho_ + y - mu_ / n_[r];
  }
  const RestorationTerms terms{xr_, dr_, zeta_, sigma_p_, sigma_n_, dual_p_, dual_n_};
  NewtonSystem& newton = method_.newton_;
  if (!newton.factor(point_, &terms)) return false;
  newton.computeStep(point_, {mu_, cr_, no_cross_, &terms}, step_);
  const double delta = newton.hessianPerturbation();
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    const double dy = step_.dy[r];
    dp_[r] = (dy - dual_p_[r]) / (sigma_p_[r] + delta);
    dn_[r] = (-dy - dual_n_[r]) / (sigma_n_[r] + delta);
    dzp_[r] = (mu_ - zp_[r] * p_[r] - zp_[r] * dp_[r]) / p_[r];
    dzn_[r] = (mu_ - zn_[r] * n_[r] - zn_[r] * dn_[r]) / n_[r];
  }
  return true;
}

double RestorationPhase::primalFraction() const {
  double alpha = 1.0;
  method_.bounds_.forEach(point_.x, point_.s,
                          [&](const Bound& b) { limitToBoundary(tau_, b.gap, step_.dgap(b), alpha); });
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    limitToBoundary(tau_, p_[r], dp_[r], alpha);
    limitToBoundary(tau_, n_[r], dn_[r], alpha);
  }
  return alpha;
}

double RestorationPhase::dualFraction() const {
  double alpha = 1.0;
  method_.bounds_.forEach(point_.x, point_.s,
                          [&](const Bound& b) { limitToBoundary(tau_, point_.z(b), step_.dz(b), alpha); });
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    limitToBoundary(tau_, zp_[r], dzp_[r], alpha);
    limitToBoundary(tau_, zn_[r], dzn_[r], alpha);
  }
  return alpha;
}

bool RestorationPhase::lineSearch(double& alpha_taken) {
  const double theta0 = theta_r_, phi0 = barrierObjective(point_.x, point_.s, p_, n_);
  // ∇φ_R ᵀ d: the proximity, the bounds' barrier, ρ − μ/p and ρ − μ/n.
  double slope = 0.0, d = 0.0;
  const auto bound = [&](const Bound& b) { d -= b.sign * mu_ / b.gap; };
  for (int j = 0; j < variables_; ++j) {
    if (method_.fixed_[j]) continue;
    d = zeta_ * dr_[j] * dr_[j] * (point_.x[j] - xr_[j]);
    method_.bounds_.ofVariable(j, point_.x, bound);
    slope += d * step_.dx[j];
  }
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    if (method_.kind_[r] == RowKind::kInequality) {
      d = 0.0;
      method_.bounds_.ofRow(r, point_.s, bound);
      slope += d * step_.ds[r];
    }
    slope += (rho_ - mu_ / p_[r]) * dp_[r] + (rho_ - mu_ / n_[r]) * dn_[r];
  }
  const double alpha_max = primalFraction();
  alpha_max_ = alpha_max;
  const double alpha_min = filter_.minimumStep(theta0, slope);
  for (double alpha = alpha_max; alpha >= alpha_min; alpha *= options_.alpha_red_factor) {
    trial_.x = point_.x + alpha * step_.dx;
    trial_.s = point_.s + alpha * step_.ds;
    trial_p_ = p_ + alpha * dp_;
    trial_n_ = n_ + alpha * dn_;
    if (!method_.evaluatePoint(trial_.x, trial_.f, trial_.g)) return false;
    const Feasibility rows = method_.feasibility(trial_.g, trial_.s, trial_.c);
    const double theta = elasticViolation(trial_.c, trial_p_, trial_n_, trial_cr_);
    const double phi = barrierObjective(trial_.x, trial_.s, trial_p_, trial_n_);
    if (!finite(theta) || !finite(phi) || !finite(trial_.f) || !filter_.accepts(theta, phi)) continue;
    const bool f_type = filter_.switching(alpha, theta0, slope);
    if (f_type ? !filter_.armijo(phi, phi0, alpha, slope) : !filter_.sufficientDecrease(theta, phi, theta0, phi0))
      continue;
    if (!f_type) filter_.add(theta0, phi0);
    accept(alpha);
    theta_r_ = theta;
    feasibility_ = rows;
    alpha_taken = alpha;
    return true;
  }
  return false;
}

void RestorationPhase::accept(double alpha) {
  const double alpha_z = dualFraction();
  point_.x.swap(trial_.x);
  point_.s.swap(trial_.s);
  point_.g.swap(trial_.g);
  point_.c.swap(trial_.c);
  point_.f = trial_.f;
  p_.swap(trial_p_);
  n_.swap(trial_n_);
  cr_.swap(trial_cr_);
  point_.y += alpha * step_.dy;
  // Each multiplier moves by α_z and stays within κ_Σ of μ / gap.
  const double k = options_.kappa_sigma;
  const auto move = [&](double& z, double dz, double gap) {
    z = std::clamp(z + alpha_z * dz, mu_ / (k * gap), k * mu_ / gap);
  };
  method_.bounds_.forEach(point_.x, point_.s, [&](const Bound& b) { move(point_.z(b), step_.dz(b), b.gap); });
  for (int r = 0; r < rows_; ++r) {
    if (method_.kind_[r] == RowKind::kFree) continue;
    move(zp_[r], dzp_[r], p_[r]);
    move(zn_[r], dzn_[r], n_[r]);
  }
}

bool RestorationPhase::restored() const {
  const double theta = feasibility_.theta, worst = feasibility_.worst;
  const double phi = point_.f - method_.mu_ * method_.logBarrier(point_.x, point_.s);
  if (!finite(phi)) return false;
  if (worst > std::max(options_.required_infeasibility_reduction * worst_start_, method_.options_.tolerance))
    return false;
  return method_.filter_.accepts(theta, phi) &&
         method_.filter_.sufficientDecrease(theta, phi, theta_start_, phi_start_);
}

void RestorationPhase::handBack() {
  Iterate& to = method_.point_;
  // The bound multipliers move as if the whole way restoration went were
  // one Newton step for z gap = μ (Ipopt's ComputeBoundMultiplierStep),
  // within the fraction to the boundary.
  const double mu = method_.mu_;
  double alpha = 1.0;
  method_.bounds_.forEach(to.x, to.s, [&](const Bound& b) {
    const VectorXd& from = b.onSlack() ? to.s : to.x;
    const VectorXd& now = b.onSlack() ? point_.s : point_.x;
    const double gap_new = b.gap + b.sign * (now[b.index] - from[b.index]);
    const double z = to.z(b);
    step_.dz(b) = (mu + z * (b.gap - gap_new)) / b.gap - z;
    limitToBoundary(method_.tau_, z, step_.dz(b), alpha);
  });
  double largest = 0.0;
  method_.bounds_.forEach(to.x, to.s, [&](const Bound& b) {
    to.z(b) += alpha * step_.dz(b);
    largest = std::max(largest, to.z(b));
  });
  if (largest > options_.bound_mult_reset_threshold)
    method_.bounds_.forEach(to.x, to.s, [&](const Bound& b) { to.z(b) = 1.0; });
  leaveAt();
  to.y.setZero();
}

void RestorationPhase::leaveAt() {
  Iterate& to = method_.point_;
  to.x = point_.x, to.s = point_.s, to.g = point_.g, to.c = point_.c, to.f = point_.f;
  to.feasibility = feasibility_;
  method_.log_barrier_known_ = false;
}

RestorationPhase::End RestorationPhase::run() {
  const End end = iterate();
  if (end != End::kRestored) leaveAt();
  return end;
}

RestorationPhase::End RestorationPhase::iterate() {
  initialize();
  method_.cross_in_use_ = &method_.no_cross_;
  for (int k = 0; k < options_.max_restoration_iterations; ++k) {
    if (method_.iterations_ >= method_.options_.max_iterations) return End::kIterationLimit;
    if (method_.stopwatch_.seconds() > method_.options_.time_limit) return End::kTimeLimit;
    const Problem& problem = method_.problem_;
    Derivatives& d = method_.derivatives_;
    const auto jacobian = [&] { return d.evaluateJacobian(problem, point_.x.data()); };
    // The Hessian of the rows alone: restoration's objective is the proximity term.
    const auto hessian = [&] { return problem.hessianValues(point_.x.data(), 0.0, point_.y.data(), d.hessian.data()); };
    if (!method_.evaluate(jacobian) || !method_.evaluate(hessian)) return End::kStuck;
    d.multiplyJacobianTransposed(point_.y, d.jty);
    // Converged without a point the method's filter takes: locally
    // infeasible. Its own error is held to acceptable_tol at most: the
    // violation it leaves is certain well before the tolerance of the solve.
    if (optimalityError(0.0) <= std::max(method_.options_.tolerance, options_.acceptable_tol)) return End::kStuck;
    updateBarrier();
    double alpha = 0.0;
    if (!computeStep() || !lineSearch(alpha)) return End::kStuck;
    IterationRecord record{method_.iterations_, true, mu_, mu_, IterationRecord::kNone,
                           IterationRecord::kNone, IterationRecord::kNone, alpha, false, feasibility_.theta};
    record.hessian_perturbation = method_.newton_.largestShift();
    record.alpha_max = alpha_max_;
    method_.record(record);
    ++method_.iterations_;
    if (restored()) {
      handBack();
      return End::kRestored;
    }
    // The line of the point restoration moved to (the main loop prints the
    // one it hands back); the problem's optimality error is not taken here.
    method_.progress_.iteration({method_.iterations_, point_.f, feasibility_.worst,
                                 std::numeric_limits<double>::quiet_NaN(), method_.stopwatch_.seconds()});
  }
  return End::kStuck;
}

}  // namespace kleg
