#include "kleg/solvers/ipm/newton_system.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kleg/solvers/ipm/kkt_cache.h"

namespace kleg {

using Eigen::VectorXd;

namespace {

// The most the local search adds to a variable whose row of H + Σ is
// diagonally dominant already: enough to make it strictly so.
constexpr double kDominanceMargin = 1e-8;
// The local search ends at this many times the largest deficit.
constexpr double kLocalSearchReach = 1e3;

}  // namespace

NewtonSystem::NewtonSystem(const Problem& problem, const std::vector<char>& fixed, const std::vector<RowKind>& kind,
                           const Bounds& bounds, Derivatives& derivatives, const IpmOptions& options)
    : n_(problem.variableCount()),
      m_(problem.constraintCount()),
      fixed_(fixed),
      kind_(kind),
      bounds_(bounds),
      derivatives_(derivatives),
      options_(options),
      hessian_pattern_(problem.hessianPattern()) {
  // Sized, not zeroed: each is written whole before it is read.
  for (VectorXd* p : {&sigma_x_, &diag_, &deficit_, &rx_, &cond_, &res_x_, &corr_x_}) p->resize(n_);
  for (VectorXd* p : {&sigma_s_, &weight_, &dtrue_, &rs_, &rc_, &jdx_, &res_c_, &corr_y_, &corr_c_, &condensed_d_,
                      &condensed_b_})
    p->resize(m_);
}

NewtonSystem::~NewtonSystem() {
  if (borrowed_) giveBackStagedKkt(std::move(borrowed_));
}

void NewtonSystem::useFactorization(const Problem& problem, StagedKkt* prepared) {
  if (prepared && prepared->madeFor(problem, fixed_)) {
    kkt_ = prepared;
  } else {
    borrowed_ = borrowStagedKkt(problem, fixed_);
    kkt_ = borrowed_.get();
  }
  diagonal_columns_ = &kkt_->diagonalColumns();
}

void NewtonSystem::condenseDiagonalColumns() {
  const std::vector<double>& jacobian = derivatives_.jacobian;
  for (const DiagonalColumn& c : *diagonal_columns_) condensed_d_[c.row] = dtrue_[c.row];
  for (const DiagonalColumn& c : *diagonal_columns_) {
    const double a = jacobian[static_cast<std::size_t>(c.entry)];
    condensed_d_[c.row] += a * a / diag_[c.column];
  }
  for (const DiagonalColumn& c : *diagonal_columns_)
    if (kind_[c.row] != RowKind::kFree)
      weight_[c.row] = 1.0 / (condensed_d_[c.row] + options_.jacobian_regularization_value);
}

void NewtonSystem::weighRow(int r, double delta, const RestorationTerms* restoration) {
  switch (kind_[r]) {
    case RowKind::kEquality: dtrue_[r] = 0.0; break;
    case RowKind::kInequality: dtrue_[r] = 1.0 / (sigma_s_[r] + delta); break;
    default: dtrue_[r] = std::numeric_limits<double>::infinity(); break;
  }
  if (restoration && kind_[r] != RowKind::kFree)
    dtrue_[r] += 1.0 / (restoration->sigma_p[r] + delta) + 1.0 / (restoration->sigma_n[r] + delta);
  weight_[r] = kind_[r] == RowKind::kFree ? 0.0 : 1.0 / (dtrue_[r] + options_.jacobian_regularization_value);
}

bool NewtonSystem::factor(const Iterate& point, const RestorationTerms* restoration) {
  std::vector<double>& hessian = derivatives_.hessian;
  const double* jacobian = derivatives_.jacobian.data();
  // Σ and the first attempt's (δ_w = 0) diagonal and weights in one pass.
  double sigma = 0.0;
  const auto addSigma = [&](const Bound& b) { sigma += point.z(b) / b.gap; };
  for (int j = 0; j < n_; ++j) {
    sigma = 0.0;
    if (!fixed_[j]) {
      bounds_.ofVariable(j, point.x, addSigma);
      if (restoration) sigma += restoration->zeta * restoration->scaling[j] * restoration->scaling[j];
    }
    sigma_x_[j] = sigma;
    diag_[j] = sigma;
  }
  for (int r = 0; r < m_; ++r) {
    sigma = 0.0;
    if (kind_[r] == RowKind::kInequality) bounds_.ofRow(r, point.s, addSigma);
    sigma_s_[r] = sigma;
    weighRow(r, 0.0, restoration);
  }
  delta_w_ = 0.0;
  largest_shift_ = 0.0;
  if (factorCounted(hessian.data(), jacobian)) return true;
  // Outside restoration, δ goes to the variables whose rows of H + Σ are
  // not diagonally dominant (the others get at most kDominanceMargin), so
  // that the curvature of a few rows (a stair edge's swing terrain) does not
  // perturb every variable; from δ ≥ the largest deficit on, H + Σ + δ is
  // positive definite there (Gershgorin). Should that search fail, the one
  // over every variable follows.
  if (restoration == nullptr) {
    dominanceDeficits(hessian);
    // Past a thousand times the largest deficit, rounding is what fails.
    const double ceiling = kLocalSearchReach * std::max(deficit_max_, options_.first_hessian_perturbation);
    if (search(PerturbationScope::kDeficientRows, hessian, jacobian, nullptr, ceiling)) return true;
  }
  return search(PerturbationScope::kEveryVariable, hessian, jacobian, restoration, options_.max_hessian_perturbation);
}

bool NewtonSystem::search(PerturbationScope scope, const std::vector<double>& hessian, const double* jacobian,
                          const RestorationTerms* restoration, double ceiling) {
  // Ipopt's search for δ_w: from the first perturbation, or from a share of
  // the last one that worked, up by a factor until M is positive definite.
  const IpmOptions& o = options_;
  const bool first = delta_w_last_ == 0.0;
  double delta = first ? o.first_hessian_perturbation
                       : std::max(o.min_hessian_perturbation, delta_w_last_ * o.perturb_dec_fact);
  for (; delta < ceiling; delta *= first ? o.perturb_inc_fact_first : o.perturb_inc_fact) {
    largest_shift_ = delta;
    if (scope == PerturbationScope::kDeficientRows) {
      delta_w_ = 0.0;
      for (int j = 0; j < n_; ++j)
        diag_[j] = sigma_x_[j] + (deficit_[j] > 0.0 ? delta : std::min(delta, kDominanceMargin));
    } else {
      delta_w_ = delta;
      for (int j = 0; j < n_; ++j) diag_[j] = sigma_x_[j] + delta;
      for (int r = 0; r < m_; ++r) weighRow(r, delta, restoration);
    }
    if (factorCounted(hessian.data(), jacobian)) {
      delta_w_last_ = delta;
      return true;
    }
  }
  return false;
}

void NewtonSystem::dominanceDeficits(const std::vector<double>& hessian) {
  // What each row of H + Σ lacks to be diagonally dominant. The slacks'
  // Σ is positive already: they get no δ in the local search.
  const SparsityPattern& pattern = hessian_pattern_;
  deficit_.setZero();
  for (int e = 0; e < pattern.nonZeros(); ++e) {
    const int r = pattern.rows[e], c = pattern.cols[e];
    const double v = hessian[static_cast<std::size_t>(e)];
    if (r == c) {
      deficit_[r] -= v;
    } else {
      deficit_[r] += std::abs(v);
      deficit_[c] += std::abs(v);
    }
  }
  deficit_max_ = 0.0;
  for (int j = 0; j < n_; ++j) {
    deficit_[j] = std::max(0.0, deficit_[j] - sigma_x_[j]);
    deficit_max_ = std::max(deficit_max_, deficit_[j]);
  }
}

bool NewtonSystem::factorCounted(const double* hessian, const double* jacobian) {
  condenseDiagonalColumns();
  if (!kkt_->factor(hessian, jacobian, diag_, weight_)) {
    ++count_.failed_factorizations;
    return false;
  }
  ++count_.factorizations;
  count_.factor_flops += 2.0 * kkt_->factorOperations();
  return true;
}

void NewtonSystem::regularizedSolve(const VectorXd& a, const VectorXd& b, VectorXd& u, VectorXd& v, VectorXd& ju) {
  // A diagonal column j of row r leaves u_j = (a_j − J_rj v_r) / d_j, which
  // takes J_rj a_j / d_j off b_r (its J_rj² / d_j is in W_r already).
  const std::vector<double>& jacobian = derivatives_.jacobian;
  const VectorXd* rows = &b;
  if (!diagonal_columns_->empty()) {
    condensed_b_ = b;
    for (const DiagonalColumn& c : *diagonal_columns_)
      condensed_b_[c.row] -= jacobian[static_cast<std::size_t>(c.entry)] * a[c.column] / diag_[c.column];
    rows = &condensed_b_;
  }
  const VectorXd& rhs = *rows;
  // Condensed: M u = a + Jᵀ W b, v = W (J u − b). Rows the fronts keep as
  // slots take their part of the right-hand side and give their multiplier
  // themselves.
  for (int r = 0; r < m_; ++r) ju[r] = kkt_->keepsRow(r) ? 0.0 : weight_[r] * rhs[r];
  derivatives_.multiplyJacobianTransposed(ju, cond_);
  for (int j = 0; j < n_; ++j) u[j] = fixed_[j] ? 0.0 : a[j] + cond_[j];
  kkt_->solve(u, rhs, v);  // 0 in the diagonal columns
  ++count_.solves;
  count_.solve_flops += 2.0 * kkt_->solveOperations();
  derivatives_.multiplyJacobian(u, ju);
  for (int r = 0; r < m_; ++r)
    if (weight_[r] == 0.0 || !kkt_->keepsRow(r)) v[r] = weight_[r] * (ju[r] - rhs[r]);
  for (const DiagonalColumn& c : *diagonal_columns_) {
    const double entry = jacobian[static_cast<std::size_t>(c.entry)];
    u[c.column] = (a[c.column] - entry * v[c.row]) / diag_[c.column];
    ju[c.row] += entry * u[c.column];
  }
}

double NewtonSystem::residualNorm(const VectorXd& a, const VectorXd& b, const VectorXd& u, const VectorXd& v) {
  derivatives_.multiplyHessian(u, res_x_);
  derivatives_.multiplyJacobianTransposed(v, cond_);
  double worst = 0.0;
  for (int j = 0; j < n_; ++j) {
    res_x_[j] = fixed_[j] ? 0.0 : a[j] - res_x_[j] - diag_[j] * u[j] - cond_[j];
    worst = std::max(worst, std::abs(res_x_[j]));
  }
  for (int r = 0; r < m_; ++r) {
    res_c_[r] = kind_[r] == RowKind::kFree ? 0.0 : b[r] - jdx_[r] + dtrue_[r] * v[r];
    worst = std::max(worst, std::abs(res_c_[r]));
  }
  return worst;
}

void NewtonSystem::solveReduced(const VectorXd& a, const VectorXd& b, VectorXd& u, VectorXd& v, bool refine) {
  regularizedSolve(a, b, u, v, jdx_);
  if (!refine) return;
  // Refinement against the system with the true dual diagonal, while the
  // regularization still shows in the residual.
  const double scale = std::max({1.0, a.lpNorm<Eigen::Infinity>(), b.lpNorm<Eigen::Infinity>()});
  double norm = residualNorm(a, b, u, v);
  for (int k = 0; k < options_.max_refinement_steps && norm > options_.residual_ratio_max * scale; ++k) {
    regularizedSolve(res_x_, res_c_, corr_x_, corr_y_, corr_c_);
    u += corr_x_;
    v += corr_y_;
    jdx_ += corr_c_;
    const double before = norm;
    norm = residualNorm(a, b, u, v);
    if (norm > options_.residual_improvement_factor * before) break;  // singular rows: keep the regularized step
  }
}

void NewtonSystem::computeStep(const Iterate& point, const StepTarget& target, Step& step) {
  // Right-hand sides of the reduced system [H + Σ, Jᵀ; J, −D] (dx, dy) = (−r_x, −r̃_c).
  const double mu = target.mu;
  const RestorationTerms* restoration = target.restoration;
  const auto barrierTerm = [&](double& r) {
    return [&r, &target, mu](const Bound& b) { r -= b.sign * ((mu - target.cross[b]) / b.gap); };
  };
  for (int j = 0; j < n_; ++j) {
    if (fixed_[j]) {
      rx_[j] = 0.0;
      continue;
    }
    const double df = restoration ? restoration->zeta * restoration->scaling[j] * restoration->scaling[j] *
                                        (point.x[j] - restoration->reference[j])
                                  : derivatives_.gradient[j];
    double r = df + derivatives_.jty[j];
    bounds_.ofVariable(j, point.x, barrierTerm(r));
    rx_[j] = -r;
  }
  for (int r = 0; r < m_; ++r) {
    rs_[r] = 0.0;
    rc_[r] = 0.0;
    if (kind_[r] == RowKind::kFree) continue;
    double rc = target.c[r];
    if (kind_[r] == RowKind::kInequality) {
      double rs = -point.y[r];
      bounds_.ofRow(r, point.s, barrierTerm(rs));
      rs_[r] = rs;
      rc += rs / (sigma_s_[r] + delta_w_);
    }
    // Δp = (Δy − r_p) / (Σ_p + δ_w) and Δn = (−Δy − r_n) / (Σ_n + δ_w) leave
    // their dual residuals in the row.
    if (restoration)
      rc += restoration->dual_p[r] / (restoration->sigma_p[r] + delta_w_) -
            restoration->dual_n[r] / (restoration->sigma_n[r] + delta_w_);
    rc_[r] = -rc;
  }
  solveReduced(rx_, rc_, step.dx, step.dy, target.refine);
  // The slacks and multipliers of variables without bounds and of other
  // rows stay 0.
  for (const int r : bounds_.inequalities()) step.ds[r] = (step.dy[r] - rs_[r]) / (sigma_s_[r] + delta_w_);
  // Δz = (μ − cross − z gap − z Δgap) / gap from the linearized z gap = μ.
  bounds_.forEachByFamily(point.x, point.s, [&](const Bound& b) {
    const double z = point.z(b);
    step.dz(b) = (mu - target.cross[b] - z * b.gap - z * step.dgap(b)) / b.gap;
  });
}

}  // namespace kleg
