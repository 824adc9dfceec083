#include "kleg/core/diagnosis/elastic_constraint.h"

#include <limits>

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

UpperBoundRows::UpperBoundRows(std::string name, std::vector<int> variables, const std::vector<double>& upper,
                               std::string what, std::string unit)
    : ConstraintBlock(std::move(name), static_cast<int>(variables.size())), variables_(std::move(variables)),
      what_(std::move(what)), unit_(std::move(unit)) {
  lower_.setConstant(-std::numeric_limits<double>::infinity());
  for (int r = 0; r < rows(); ++r) upper_[r] = upper[static_cast<std::size_t>(r)];
}

void UpperBoundRows::values(const double* x, double* g) const {
  for (int r = 0; r < rows(); ++r) g[r] = x[variables_[static_cast<std::size_t>(r)]];
}

void UpperBoundRows::jacobian(const double*, SparseWriter& jacobian) const {
  for (int r = 0; r < rows(); ++r) jacobian.add(r, variables_[static_cast<std::size_t>(r)], 1.0);
}

RowMeaning UpperBoundRows::describeRow(int row) const {
  return variableRow(variables_[static_cast<std::size_t>(row)], what_, unit_);
}

}  // namespace kleg
