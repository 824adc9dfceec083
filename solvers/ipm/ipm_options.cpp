#include "kleg/solvers/ipm/ipm_options.h"

#include <cmath>
#include <cstdio>

namespace kleg {
namespace {

/// What a value must be.
enum class Rule { kPositive, kNonNegative, kOpenUnit, kHalfUnit, kAboveOne, kAtLeastOne, kCount, kPositiveCount };

struct Entry {
  IpmOptions::Field field;
  Rule rule;
};

#define KLEG_REAL(name, rule) {{#name, &IpmOptions::name, nullptr}, Rule::rule}
#define KLEG_INTEGER(name, rule) {{#name, nullptr, &IpmOptions::name}, Rule::rule}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> list{
      KLEG_REAL(bound_push, kPositive),
      KLEG_REAL(bound_frac, kHalfUnit),
      KLEG_REAL(mu_init, kPositive),
      KLEG_REAL(warm_start_bound_push, kPositive),
      KLEG_REAL(warm_start_mult_bound_push, kPositive),
      KLEG_REAL(mu_min_fact, kPositive),
      KLEG_REAL(barrier_tol_factor, kPositive),
      KLEG_REAL(mu_linear_decrease_factor, kOpenUnit),
      KLEG_REAL(mu_superlinear_decrease_power, kAboveOne),
      KLEG_REAL(tau_min, kOpenUnit),
      KLEG_REAL(kappa_sigma, kAtLeastOne),
      KLEG_REAL(predictor_feasibility_factor, kPositive),
      KLEG_REAL(predictor_sigma_power, kPositive),
      KLEG_INTEGER(max_centrality_correctors, kCount),
      KLEG_REAL(centrality_step_increase, kOpenUnit),
      KLEG_REAL(centrality_beta_min, kOpenUnit),
      KLEG_REAL(centrality_beta_max, kAboveOne),
      KLEG_REAL(centrality_acceptance, kOpenUnit),
      KLEG_REAL(centrality_threshold, kPositive),
      KLEG_REAL(theta_max_fact, kPositive),
      KLEG_REAL(theta_min_fact, kPositive),
      KLEG_REAL(gamma_theta, kOpenUnit),
      KLEG_REAL(gamma_phi, kOpenUnit),
      KLEG_REAL(eta_phi, kHalfUnit),
      KLEG_REAL(delta, kPositive),
      KLEG_REAL(s_phi, kAboveOne),
      KLEG_REAL(s_theta, kAboveOne),
      KLEG_REAL(alpha_min_frac, kOpenUnit),
      KLEG_REAL(alpha_red_factor, kOpenUnit),
      KLEG_INTEGER(max_soc, kCount),
      KLEG_REAL(kappa_soc, kPositive),
      KLEG_REAL(tiny_step_tol, kNonNegative),
      KLEG_REAL(first_hessian_perturbation, kPositive),
      KLEG_REAL(min_hessian_perturbation, kPositive),
      KLEG_REAL(max_hessian_perturbation, kPositive),
      KLEG_REAL(perturb_inc_fact_first, kAboveOne),
      KLEG_REAL(perturb_inc_fact, kAboveOne),
      KLEG_REAL(perturb_dec_fact, kOpenUnit),
      KLEG_REAL(jacobian_regularization_value, kPositive),
      KLEG_INTEGER(max_refinement_steps, kCount),
      KLEG_REAL(residual_ratio_max, kPositive),
      KLEG_REAL(residual_improvement_factor, kOpenUnit),
      KLEG_REAL(required_infeasibility_reduction, kOpenUnit),
      KLEG_INTEGER(max_restoration_iterations, kPositiveCount),
      KLEG_REAL(resto_penalty_parameter, kPositive),
      KLEG_REAL(resto_proximity_weight, kPositive),
      KLEG_REAL(bound_mult_reset_threshold, kPositive),
      KLEG_REAL(acceptable_tol, kPositive),
      KLEG_REAL(s_max, kAtLeastOne),
  };
  return list;
}

#undef KLEG_REAL
#undef KLEG_INTEGER

/// Why `v` breaks `rule`, or null.
const char* broken(Rule rule, double v) {
  switch (rule) {
    case Rule::kPositive: return v > 0.0 && std::isfinite(v) ? nullptr : "must be positive and finite";
    case Rule::kNonNegative: return v >= 0.0 && std::isfinite(v) ? nullptr : "must be at least 0 and finite";
    case Rule::kOpenUnit: return v > 0.0 && v < 1.0 ? nullptr : "must be in (0, 1)";
    case Rule::kHalfUnit: return v > 0.0 && v <= 0.5 ? nullptr : "must be in (0, 0.5]";
    case Rule::kAboveOne: return v > 1.0 && std::isfinite(v) ? nullptr : "must be above 1 and finite";
    case Rule::kAtLeastOne: return v >= 1.0 && std::isfinite(v) ? nullptr : "must be at least 1 and finite";
    case Rule::kCount: return v >= 0.0 ? nullptr : "must be an integer of at least 0";
    case Rule::kPositiveCount: return v >= 1.0 ? nullptr : "must be a positive integer";
  }
  return nullptr;
}

}  // namespace

const std::vector<IpmOptions::Field>& IpmOptions::fields() {
  static const std::vector<Field> list = [] {
    std::vector<Field> out;
    for (const Entry& e : entries()) out.push_back(e.field);
    return out;
  }();
  return list;
}

const IpmOptions::Field* IpmOptions::find(const std::string& key) {
  for (const Field& f : fields())
    if (key == f.name) return &f;
  return nullptr;
}

double IpmOptions::get(const Field& field) const { return field.real ? this->*field.real : this->*field.integer; }

std::string IpmOptions::set(const Field& field, double value) {
  if (field.real) {
    this->*field.real = value;
    return "";
  }
  if (!(std::abs(value) < 1e9) || value != std::floor(value)) return "must be an integer";
  this->*field.integer = static_cast<int>(value);
  return "";
}

std::string IpmOptions::validate() const {
  for (const Entry& e : entries())
    if (const char* why = broken(e.rule, get(e.field))) return std::string(e.field.name) + ": " + why;
  if (!(theta_min_fact < theta_max_fact)) return "theta_min_fact: must be below theta_max_fact";
  if (!(min_hessian_perturbation <= first_hessian_perturbation))
    return "min_hessian_perturbation: must be at most first_hessian_perturbation";
  if (!(first_hessian_perturbation < max_hessian_perturbation))
    return "max_hessian_perturbation: must be above first_hessian_perturbation";
  return "";
}

}  // namespace kleg
