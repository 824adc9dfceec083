#include "kleg/core/nlp/elastic_constraint.h"

namespace kleg {

ElasticConstraint::ElasticConstraint(const ConstraintBlock& original, std::vector<int> plus, std::vector<int> minus)
    : ConstraintBlock(original.name(), original.rows()), original_(original), plus_(std::move(plus)),
      minus_(std::move(minus)) {
  lower_ = original.lower();
  upper_ = original.upper();
}

ElasticConstraint::ElasticConstraint(std::unique_ptr<const ConstraintBlock> owned, std::vector<int> plus,
                                     std::vector<int> minus)
    : ElasticConstraint(*owned, std::move(plus), std::move(minus)) {
  owned_ = std::move(owned);
}

void ElasticConstraint::values(const double* x, double* g) const {
  original_.values(x, g);
  for (int r = 0; r < rows(); ++r) {
    if (plus_[static_cast<std::size_t>(r)] >= 0) g[r] -= x[plus_[static_cast<std::size_t>(r)]];
    if (minus_[static_cast<std::size_t>(r)] >= 0) g[r] += x[minus_[static_cast<std::size_t>(r)]];
  }
}

void ElasticConstraint::jacobian(const double* x, SparseWriter& jacobian) const {
  original_.jacobian(x, jacobian);
  for (int r = 0; r < rows(); ++r) {
    if (plus_[static_cast<std::size_t>(r)] >= 0) jacobian.add(r, plus_[static_cast<std::size_t>(r)], -1.0);
    if (minus_[static_cast<std::size_t>(r)] >= 0) jacobian.add(r, minus_[static_cast<std::size_t>(r)], 1.0);
  }
}

void ElasticConstraint::hessian(const double* x, const double* multipliers, SparseWriter& hessian) const {
  original_.hessian(x, multipliers, hessian);  // the slacks enter linearly
}

}  // namespace kleg
