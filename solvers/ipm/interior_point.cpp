#include "kleg/solvers/ipm/interior_point.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace kleg {
namespace {

using Eigen::VectorXd;

// A stalled solve whose largest row residual is within this many machine
// epsilons of the rows' scale is as feasible as doubles can tell: it ends
// `acceptable` (or `error` short of optimality), never `infeasible`.
constexpr double kRoundingEpsilons = 1e4;
// The filter gains at most one entry per iteration; room for more than this
// many is not taken ahead.
constexpr int kFilterRoomMax = 100000;

bool finite(double v) { return std::isfinite(v); }

/// The fraction to the boundary: α ≤ τ gap / −step for a step towards it.
void limitToBoundary(double tau, double gap, double step, double& alpha) {
  if (step < 0.0) alpha = std::min(alpha, -tau * gap / step);
}

}  // namespace

InteriorPoint::InteriorPoint(const Problem& problem, const SolverOptions& options, const IpmOptions& ipm,
                             ProgressPrinter& progress, Stopwatch& stopwatch, EvaluationFailure& failure,
                             StagedKkt* prepared)
    : problem_(problem),
      options_(options),
      ipm_(ipm),
      progress_(progress),
      stopwatch_(stopwatch),
      failure_(failure),
      n_(problem.variableCount()),
      m_(problem.constraintCount()),
      xl_(problem.variableLower()),
      xu_(problem.variableUpper()),
      gl_(problem.constraintLower()),
      gu_(problem.constraintUpper()),
      fixed_(fixedVariables(xl_, xu_)),
      kind_(rowKinds(gl_, gu_)),
      bounds_(xl_, xu_, gl_, gu_, boundedVariables(xl_, xu_, fixed_), inequalityRows(kind_)),
      derivatives_(problem, fixed_),
      newton_(problem, fixed_, kind_, bounds_, derivatives_, ipm),
      filter_(ipm),
      correctors_(ipm, n_, m_),
      restoration_(*this, ipm, n_, m_) {
  // Sized once: the iterations do not allocate.
  point_.resize(n_, m_);
  trial_.allocate(n_, m_);  // a trial has x, s, f, g and c alone, written before read
  step_.resize(n_, m_);
  saved_.allocate(n_, m_);  // a copy of the step, written before read
  cross_.setZero(n_, m_);
  no_cross_.setZero(n_, m_);
  soc_c_.resize(m_);
  // Last, once the solve's workspace is sized: a factorization analysed
  // here outlives the solve (kkt_cache.h), and allocated after the
  // workspace it leaves that memory to the next solve's workspace, already
  // mapped, where allocated before it the workspace's memory went back to
  // the system at the end of every solve and was faulted in anew.
  newton_.useFactorization(problem, prepared);
  derivatives_.useOrder(newton_.jacobianOrder());
}

double InteriorPoint::pushInside(double v, double lo, double hi) const {
  const bool has_lo = finite(lo), has_hi = finite(hi);
  if (has_lo && has_hi) {
    const double pl = std::min(ipm_.bound_push * std::max(1.0, std::abs(lo)), ipm_.bound_frac * (hi - lo));
    const double pu = std::min(ipm_.bound_push * std::max(1.0, std::abs(hi)), ipm_.bound_frac * (hi - lo));
    return std::clamp(v, lo + pl, hi - pu);
  }
  if (has_lo) return std::max(v, lo + ipm_.bound_push * std::max(1.0, std::abs(lo)));
  if (has_hi) return std::min(v, hi - ipm_.bound_push * std::max(1.0, std::abs(hi)));
  return v;
}

void InteriorPoint::initialize(const StartPoint* start) {
  point_.x = start ? start->x : problem_.initialGuess();
  const double barrier = start && start->barrier > 0.0 ? start->barrier : ipm_.mu_init;
  mu_ = start ? std::max(barrier, muMin()) : barrier;
  tau_ = std::max(ipm_.tau_min, 1.0 - mu_);
  for (int j = 0; j < n_; ++j) point_.x[j] = fixed_[j] ? xl_[j] : pushInside(point_.x[j], xl_[j], xu_[j]);
  point_.zl.setZero();
  point_.zu.setZero();
  for (const int j : bounds_.bounded())
    bounds_.ofVariable(j, point_.x, [&](const Bound& b) {
      // On the central path, z = μ / slack, unless the start brings its own.
      double& z = point_.z(b);
      z = mu_ / b.gap;
      if (start && z > 0.0) {
        const VectorXd& given = b.family == BoundFamily::kLowerX ? start->lower_multipliers : start->upper_multipliers;
        z = std::max(given[j], ipm_.warm_start_mult_bound_push * z);
      }
    });
  // Without a start, the model's guess of the rows' multipliers (zero unless it knows some).
  point_.y = start ? start->row_multipliers : problem_.initialMultipliers();
}

void InteriorPoint::initializeSlacks() {
  for (int r = 0; r < m_; ++r)
    point_.s[r] = kind_[r] == RowKind::kInequality ? pushInside(point_.g[r], gl_[r], gu_[r]) : 0.0;
  point_.vl.setZero();
  point_.vu.setZero();
  for (const int r : bounds_.inequalities())
    bounds_.ofRow(r, point_.s, [&](const Bound& b) {
      double& v = point_.z(b);
      v = mu_ / b.gap;
      // The row multiplier y (of a start, or the model's guess) is −v_L + v_U
      // of its slack: each side takes −sign·y where that is positive.
      const double given = -b.sign * point_.y[r];
      if (given > 0.0 && v > 0.0) v = std::max(v, given);
    });
}

Feasibility InteriorPoint::feasibility(const VectorXd& g, const VectorXd& s, VectorXd& c) const {
  Feasibility f;
  for (int r = 0; r < m_; ++r) {
    c[r] = residual(r, g, s);
    const double v = std::abs(c[r]);
    f.theta += v;
    f.worst = std::max(f.worst, v);
  }
  return f;
}

double InteriorPoint::logBarrier(const VectorXd& x, const VectorXd& s) const {
  double sum = 0.0;
  bounds_.forEach(x, s, [&](const Bound& b) { sum += std::log(b.gap); });
  return sum;
}

InteriorPoint::Errors InteriorPoint::optimalityError(double mu) const {
  Errors e[2];
  optimalityErrors(mu, mu, e);
  return e[0];
}

void InteriorPoint::optimalityErrors(double mu0, double mu1, Errors (&e)[2]) const {
  // One pass for both barriers: only the complementarity depends on μ.
  double dual = 0.0, c0 = 0.0, c1 = 0.0;
  double multipliers = 0.0;
  int count = 0;
  double products = 0.0;
  int bounds = 0;
  const auto complement = [&](double product) {
    c0 = std::max(c0, std::abs(product - mu0));
    c1 = std::max(c1, std::abs(product - mu1));
    products += product;
    ++bounds;
  };
  const auto complementBound = [&](const Bound& b) { complement(b.gap * point_.z(b)); };
  for (int j = 0; j < n_; ++j) {
    if (fixed_[j]) continue;
    dual = std::max(dual, std::abs(derivatives_.gradient[j] + derivatives_.jty[j] - point_.zl[j] + point_.zu[j]));
    bounds_.ofVariable(j, point_.x, complementBound);
    multipliers += point_.zl[j] + point_.zu[j];
    ++count;
  }
  for (int r = 0; r < m_; ++r) {
    multipliers += std::abs(point_.y[r]);
    ++count;
    if (kind_[r] != RowKind::kInequality) continue;
    dual = std::max(dual, std::abs(-point_.y[r] - point_.vl[r] + point_.vu[r]));
    bounds_.ofRow(r, point_.s, complementBound);
    multipliers += point_.vl[r] + point_.vu[r];
  }
  const double primal = point_.feasibility.worst;
  const double sd = std::max(ipm_.s_max, multipliers / std::max(1, count)) / ipm_.s_max;
  const double complementarity[2] = {c0, c1};
  for (int k = 0; k < 2; ++k) {
    e[k].dual = dual;
    e[k].primal = primal;
    e[k].complementarity = complementarity[k];
    e[k].scaled = std::max({dual / sd, primal, complementarity[k] / sd});
    e[k].mean_product = bounds > 0 ? products / bounds : 0.0;
  }
}

double InteriorPoint::meanComplementarity(double alpha_p, double alpha_d) const {
  double sum = 0.0;
  int count = 0;
  bounds_.forEach(point_.x, point_.s, [&](const Bound& b) {
    sum += (b.gap + alpha_p * step_.dgap(b)) * (point_.z(b) + alpha_d * step_.dz(b));
    ++count;
  });
  return count > 0 ? sum / count : 0.0;
}

void InteriorPoint::adaptBarrier(double mu_min, const Errors& error) {
  cross_in_use_ = &no_cross_;
  const double mean = error.mean_product;
  record_.mean_complementarity = mean;
  if (error.primal > ipm_.predictor_feasibility_factor * mean) {
    computeStep(point_.c);
    return;
  }
  const double mu = mu_;
  mu_ = 0.0;
  // The affine-scaling predictor. It only sets σ and the corrector's
  // second-order terms, so the regularized solve is accurate enough.
  computeStep(point_.c, /*refine=*/false);
  mu_ = mu;
  const StepFractions affine = fractionsToBoundary(bounds_, point_, step_, 1.0);
  const double mean_affine = meanComplementarity(affine.primal, affine.dual);
  const double sigma = mean > 0.0 ? std::pow(std::max(0.0, mean_affine) / mean, ipm_.predictor_sigma_power) : 1.0;
  record_.mean_affine = mean_affine, record_.sigma = sigma;
  const double next = std::max(mu_min, std::min(mu_, sigma * mean));
  if (next < mu_) {
    lowerBarrier(next);
  }
  // The corrector: the affine step's second-order terms come off μ.
  bounds_.forEachByFamily(point_.x, point_.s, [&](const Bound& b) { cross_[b] = step_.dgap(b) * step_.dz(b); });
  cross_in_use_ = &cross_;
  computeStep(point_.c);
  // The correctors centre the products around μ. Where the predictor asked
  // for a larger μ than the monotone barrier allows (σ μ̄ > μ), the iterate
  // lies far from this barrier's path, and they would pull it off course.
  if (sigma * mean > mu_) return;
  int correctors = 0;
  cross_in_use_ = &correctors_.improve(newton_, bounds_, point_, mu_, tau_, cross_, step_, correctors);
  record_.centrality_correctors = correctors;
}

double InteriorPoint::fractionToBoundary(double tau) const {
  double alpha = 1.0;
  bounds_.forEachByFamily(point_.x, point_.s, [&](const Bound& b) { limitToBoundary(tau, b.gap, step_.dgap(b), alpha); });
  return alpha;
}

double InteriorPoint::dualFractionToBoundary(double tau) const {
  double alpha = 1.0;
  bounds_.forEachByFamily(point_.x, point_.s, [&](const Bound& b) {
    const double z = point_.z(b), dz = step_.dz(b);
    if (dz < 0.0 && z > 0.0) alpha = std::min(alpha, -tau * z / dz);
  });
  return alpha;
}

void InteriorPoint::trialPoint(double alpha, const VectorXd& dx, const VectorXd& ds) {
  trial_.x = point_.x + alpha * dx;
  trial_.s = point_.s + alpha * ds;
}

void InteriorPoint::acceptTrial(double alpha, const Feasibility& trial) {
  const double alpha_z = dualFractionToBoundary(tau_);
  record_.alpha_dual = alpha_z;
  log_barrier_known_ = false;  // x moves: its barrier is not known yet
  point_.x.swap(trial_.x);
  point_.s.swap(trial_.s);
  point_.g.swap(trial_.g);
  point_.c.swap(trial_.c);
  point_.f = trial_.f;
  point_.feasibility = trial;
  point_.y += alpha * step_.dy;
  // Each bound multiplier moves by α_z and stays within κ_Σ of μ / slack.
  bounds_.forEachByFamily(point_.x, point_.s, [&](const Bound& b) {
    double& z = point_.z(b);
    z = std::clamp(z + alpha_z * step_.dz(b), mu_ / (ipm_.kappa_sigma * b.gap), ipm_.kappa_sigma * mu_ / b.gap);
  });
}

double InteriorPoint::acceptLineSearchTrial(double alpha, const TrialValues& trial, bool f_type,
                                            const SearchStart& from) {
  if (!f_type) filter_.add(from.theta, from.phi);
  acceptTrial(alpha, trial.feasibility);
  log_barrier_ = trial.log_barrier, log_barrier_known_ = true;
  return alpha;
}

void InteriorPoint::slopeAndFraction(double& slope, double& alpha_max) const {
  slope = 0.0, alpha_max = 1.0;
  // A bound's part of ∇φ: −μ/gap on the lower side, +μ/gap on the upper one.
  double d = 0.0;
  const auto bound = [&](const Bound& b) {
    d -= b.sign * mu_ / b.gap;
    limitToBoundary(tau_, b.gap, step_.dgap(b), alpha_max);
  };
  for (int j = 0; j < n_; ++j) {
    if (fixed_[j]) continue;
    d = derivatives_.gradient[j];
    bounds_.ofVariable(j, point_.x, bound);
    slope += d * step_.dx[j];
  }
  for (const int r : bounds_.inequalities()) {
    d = 0.0;
    bounds_.ofRow(r, point_.s, bound);
    slope += d * step_.ds[r];
  }
}

bool InteriorPoint::evaluateTrial(double alpha, TrialValues& values) {
  trialPoint(alpha, step_.dx, step_.ds);
  if (!evaluatePoint(trial_.x, trial_.f, trial_.g)) return false;
  values.feasibility = feasibility(trial_.g, trial_.s, trial_.c);
  values.log_barrier = logBarrier(trial_.x, trial_.s);
  values.phi = trial_.f - mu_ * values.log_barrier;
  return true;
}

bool InteriorPoint::acceptable(const SearchStart& from, double alpha, const TrialValues& trial, bool& f_type) const {
  const double theta = trial.feasibility.theta, phi = trial.phi;
  if (!finite(phi) || !finite(theta) || !filter_.accepts(theta, phi)) return false;
  f_type = filter_.switching(alpha, from.theta, from.slope);
  if (f_type) return filter_.armijo(phi, from.phi, alpha, from.slope);
  return filter_.sufficientDecrease(theta, phi, from.theta, from.phi);
}

InteriorPoint::Correction InteriorPoint::correct(const SearchStart& from, double alpha, double theta_t,
                                                 double& alpha_taken) {
  saved_ = step_;
  for (int r = 0; r < m_; ++r) soc_c_[r] = alpha * point_.c[r] + trial_.c[r];
  double theta_soc_old = theta_t, theta_soc = theta_t;
  for (int p = 0; p < ipm_.max_soc && (p == 0 || theta_soc <= ipm_.kappa_soc * theta_soc_old); ++p) {
    computeStep(soc_c_);
    const double alpha_soc = fractionToBoundary(tau_);
    TrialValues corrected;
    if (!evaluateTrial(alpha_soc, corrected)) return Correction::kFailed;
    theta_soc_old = theta_soc;
    theta_soc = corrected.feasibility.theta;
    bool f_type = false;
    if (acceptable(from, alpha, corrected, f_type)) {
      alpha_taken = acceptLineSearchTrial(alpha_soc, corrected, f_type, from);
      record_.second_order_correction = true;
      return Correction::kAccepted;
    }
    for (int r = 0; r < m_; ++r) soc_c_[r] = alpha_soc * soc_c_[r] + trial_.c[r];
  }
  step_ = saved_;
  return Correction::kRejected;
}

bool InteriorPoint::lineSearch(double& alpha_taken) {
  SearchStart from;
  from.theta = point_.feasibility.theta;
  // The accepted trial's log barrier serves for any μ.
  if (!log_barrier_known_) log_barrier_ = logBarrier(point_.x, point_.s), log_barrier_known_ = true;
  from.phi = point_.f - mu_ * log_barrier_;
  double alpha_max = 1.0;
  slopeAndFraction(from.slope, alpha_max);
  record_.alpha_max = alpha_max;
  const double alpha_min = filter_.minimumStep(from.theta, from.slope);
  for (double alpha = alpha_max; alpha >= alpha_min; alpha *= ipm_.alpha_red_factor) {
    TrialValues trial;
    if (!evaluateTrial(alpha, trial)) return false;
    bool f_type = false;
    if (acceptable(from, alpha, trial, f_type)) {
      alpha_taken = acceptLineSearchTrial(alpha, trial, f_type, from);
      return true;
    }
    // Second-order correction: the full step was rejected while it raised θ.
    const double theta_t = trial.feasibility.theta;
    if (alpha == alpha_max && finite(theta_t) && theta_t >= from.theta) {
      const Correction correction = correct(from, alpha, theta_t, alpha_taken);
      if (correction != Correction::kRejected) return correction == Correction::kAccepted;
    }
  }
  alpha_taken = 0.0;
  return false;
}

double InteriorPoint::rowScale() const {
  double scale = 1.0;
  for (int r = 0; r < m_; ++r) {
    if (kind_[r] == RowKind::kFree) continue;
    scale = std::max(scale, std::abs(point_.g[r]));
    if (finite(gl_[r])) scale = std::max(scale, std::abs(gl_[r]));
    if (finite(gu_[r])) scale = std::max(scale, std::abs(gu_[r]));
  }
  return scale;
}

bool InteriorPoint::feasibleToRounding() const {
  return point_.feasibility.worst <= kRoundingEpsilons * std::numeric_limits<double>::epsilon() * rowScale();
}

BackendEnd InteriorPoint::finish(SolverStatus status, std::string message) const {
  if (end_) {
    end_->x = point_.x;
    end_->row_multipliers = point_.y;
    end_->lower_multipliers = point_.zl;
    end_->upper_multipliers = point_.zu;
    end_->barrier = mu_;
  }
  return BackendEnd{status, "kleg-ipm: " + std::move(message), iterations_, point_.x};
}

BackendEnd InteriorPoint::failedEvaluation() const {
  return finish(SolverStatus::kError, "stopped at a failed evaluation");
}

BackendEnd InteriorPoint::finishStalled(const char* why) {
  if (!evaluateDerivatives()) return failedEvaluation();
  derivatives_.multiplyJacobianTransposed(point_.y, derivatives_.jty);
  const Errors error = optimalityError(0.0);
  char text[200];
  std::snprintf(text, sizeof text,
                "%s with the rows met to rounding (largest residual %.3e, scale %.3e), scaled optimality error %.3e",
                why, point_.feasibility.worst, rowScale(), error.scaled);
  return finish(error.scaled <= ipm_.acceptable_tol ? SolverStatus::kAcceptable : SolverStatus::kError, text);
}

std::optional<BackendEnd> InteriorPoint::stoppingTest(const Errors& error) const {
  if (error.scaled <= options_.tolerance && error.primal <= options_.tolerance)
    return finish(SolverStatus::kConverged, "optimal solution found");
  if (iterations_ >= options_.max_iterations)
    return finish(SolverStatus::kMaxIterations, "maximum number of iterations exceeded");
  if (stopwatch_.seconds() > options_.time_limit)
    return finish(SolverStatus::kTimeLimit, "stopped at the wall-time limit");
  return std::nullopt;
}

void InteriorPoint::updateBarrier(double mu_min, double barrier_error) {
  for (; mu_ > mu_min && barrier_error <= ipm_.barrier_tol_factor * mu_; barrier_error = optimalityError(mu_).scaled)
    lowerBarrier(std::max(mu_min, std::min(ipm_.mu_linear_decrease_factor * mu_,
                                           std::pow(mu_, ipm_.mu_superlinear_decrease_power))));
}

bool InteriorPoint::tinyStep() const {
  for (int j = 0; j < n_; ++j)
    if (std::abs(step_.dx[j]) > ipm_.tiny_step_tol * (1.0 + std::abs(point_.x[j]))) return false;
  return true;
}

bool InteriorPoint::takeFullStep() {
  trialPoint(1.0, step_.dx, step_.ds);
  if (!evaluatePoint(trial_.x, trial_.f, trial_.g)) return false;
  acceptTrial(1.0, feasibility(trial_.g, trial_.s, trial_.c));
  return true;
}

std::optional<BackendEnd> InteriorPoint::recover() {
  if (failure_.failed()) return failedEvaluation();
  // Rows met to rounding leave restoration nothing to reduce.
  if (feasibleToRounding()) return finishStalled("the line search failed");
  switch (restoration_.run()) {
    case RestorationPhase::End::kRestored: return std::nullopt;
    case RestorationPhase::End::kIterationLimit:
      return finish(SolverStatus::kMaxIterations, "maximum number of iterations exceeded in restoration");
    case RestorationPhase::End::kTimeLimit: return finish(SolverStatus::kTimeLimit, "stopped at the wall-time limit");
    case RestorationPhase::End::kStuck: break;
  }
  if (failure_.failed()) return failedEvaluation();
  if (feasibleToRounding()) return finishStalled("restoration could not reduce the violation");
  const bool infeasible = point_.feasibility.worst > options_.tolerance;
  return finish(infeasible ? SolverStatus::kInfeasible : SolverStatus::kError,
                infeasible ? "converged to a point of local infeasibility" : "restoration failed");
}

BackendEnd InteriorPoint::run(const StartPoint* start, StartPoint* end) {
  end_ = end;
  initialize(start);
  if (!evaluatePoint(point_.x, point_.f, point_.g)) return failedEvaluation();
  initializeSlacks();
  point_.feasibility = feasibility(point_.g, point_.s, point_.c);
  filter_.setLimits(point_.feasibility.theta);
  // At most one filter entry per iteration: sized here, not in the loop.
  filter_.reserve(static_cast<std::size_t>(std::min(options_.max_iterations, kFilterRoomMax)) + 2);
  const double mu_min = muMin();

  for (;;) {
    // The derivatives, the optimality error at μ = 0 and at μ, and the stop.
    if (!evaluateDerivatives()) return failedEvaluation();
    derivatives_.multiplyJacobianTransposed(point_.y, derivatives_.jty);
    Errors errors[2];
    optimalityErrors(0.0, mu_, errors);
    const Errors& error = errors[0];
    progress_.iteration({iterations_, point_.f, error.primal, error.dual, stopwatch_.seconds()});
    if (const std::optional<BackendEnd> stop = stoppingTest(error)) return *stop;
    record_ = IterationRecord{};
    record_.iteration = iterations_;

    // The barrier: monotone, then Mehrotra's predictor with the step.
    updateBarrier(mu_min, errors[1].scaled);
    record_.mu_before = mu_;
    const auto hessian = [&] {
      return problem_.hessianValues(point_.x.data(), 1.0, point_.y.data(), derivatives_.hessian.data());
    };
    if (!evaluate(hessian))
      return failedEvaluation();
    if (!newton_.factor(point_, nullptr))
      return finish(SolverStatus::kError, "no regularization gives the Newton matrix its inertia");
    record_.hessian_perturbation = newton_.largestShift();
    adaptBarrier(mu_min, error);
    record_.mu = mu_;

    // The step: taken whole when tiny, else by the filter line search, else restoration.
    double alpha = 1.0;
    if (tinyStep()) {
      if (!takeFullStep()) return failedEvaluation();
    } else if (!lineSearch(alpha)) {
      if (const std::optional<BackendEnd> stop = recover()) return *stop;
      continue;  // restoration counted its own iterations
    }
    record_.alpha = alpha, record_.theta = point_.feasibility.theta;
    record(record_);
    ++iterations_;
  }
}

}  // namespace kleg
