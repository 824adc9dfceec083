#include "kleg/core/nlp/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kleg {
namespace {

void checkCount(const char* what, int emitted, int declared) {
  if (emitted != declared)
    throw std::logic_error(std::string(what) + ": a block emitted " + std::to_string(emitted) +
                           " entries where its pattern has " + std::to_string(declared));
}

}  // namespace

Problem::Problem(std::vector<VariableBlock> variables, std::vector<std::unique_ptr<ConstraintBlock>> constraints,
                 std::vector<QuadraticCost> costs)
    : variables_(std::move(variables)), constraints_(std::move(constraints)), costs_(std::move(costs)) {
  for (const VariableBlock& block : variables_) {
    if (block.offset != variable_count_)
      throw std::logic_error("variable block '" + block.name + "' does not follow the previous block");
    variable_count_ += block.size;
  }
  initial_.resize(variable_count_);
  x_lower_.resize(variable_count_);
  x_upper_.resize(variable_count_);
  for (const VariableBlock& block : variables_) {
    initial_.segment(block.offset, block.size) = block.initial;
    x_lower_.segment(block.offset, block.size) = block.lower;
    x_upper_.segment(block.offset, block.size) = block.upper;
  }

  for (const auto& block : constraints_) {
    constraint_offsets_.push_back(constraint_count_);
    constraint_count_ += block->rows();
  }
  g_lower_.resize(constraint_count_);
  g_upper_.resize(constraint_count_);
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    g_lower_.segment(constraint_offsets_[b], constraints_[b]->rows()) = constraints_[b]->lower();
    g_upper_.segment(constraint_offsets_[b], constraints_[b]->rows()) = constraints_[b]->upper();
  }

  // Record the patterns once, at the initial guess.
  const double* x0 = initial_.data();
  std::vector<std::pair<int, int>> recorded;
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    SparseWriter writer = SparseWriter::recorder(&recorded, false);
    writer.setRowOffset(constraint_offsets_[b]);
    constraints_[b]->jacobian(x0, writer);
    jacobian_counts_.push_back(writer.count());
  }
  jacobian_ = compressPattern(recorded, &jacobian_slots_);

  recorded.clear();
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(std::max(constraint_count_, 1));
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    SparseWriter writer = SparseWriter::recorder(&recorded, true);
    constraints_[b]->hessian(x0, ones.data(), writer);
    hessian_counts_.push_back(writer.count());
  }
  cost_hessian_first_slot_ = static_cast<int>(recorded.size());
  // w AᵀA: each residual row contributes w a_p a_q for every pair of its entries.
  for (const QuadraticCost& cost : costs_) {
    std::vector<std::vector<QuadraticCost::Coefficient>> rows(static_cast<std::size_t>(cost.residualCount()));
    for (const auto& c : cost.coefficients) rows[static_cast<std::size_t>(c.row)].push_back(c);
    for (const auto& row : rows) {
      for (std::size_t p = 0; p < row.size(); ++p) {
        for (std::size_t q = 0; q <= p; ++q) {
          const int i = std::max(row[p].col, row[q].col);
          const int j = std::min(row[p].col, row[q].col);
          recorded.emplace_back(i, j);
          cost_hessian_.push_back(cost.weight * row[p].value * row[q].value);
        }
      }
    }
  }
  hessian_ = compressPattern(recorded, &hessian_slots_);

  // Residual form of the objective.
  std::vector<std::pair<int, int>> residual_entries;
  std::vector<double> residual_values;
  for (const QuadraticCost& cost : costs_) {
    const double scale = std::sqrt(cost.weight);
    for (const auto& c : cost.coefficients) {
      residual_entries.emplace_back(residual_count_ + c.row, c.col);
      residual_values.push_back(scale * c.value);
    }
    residual_count_ += cost.residualCount();
  }
  std::vector<int> residual_slots;
  residual_jacobian_ = compressPattern(residual_entries, &residual_slots);
  residual_jacobian_values_.assign(static_cast<std::size_t>(residual_jacobian_.nonZeros()), 0.0);
  for (std::size_t k = 0; k < residual_values.size(); ++k)
    residual_jacobian_values_[static_cast<std::size_t>(residual_slots[k])] += residual_values[k];
}

Problem::Problem(Problem&&) noexcept = default;
Problem& Problem::operator=(Problem&&) noexcept = default;
Problem::~Problem() = default;

double Problem::costValue(const QuadraticCost& cost, const double* x) const {
  thread_local std::vector<double> r;
  r.assign(cost.targets.begin(), cost.targets.end());
  for (double& v : r) v = -v;
  for (const auto& c : cost.coefficients) r[static_cast<std::size_t>(c.row)] += c.value * x[c.col];
  double sum = 0.0;
  for (double v : r) sum += v * v;
  return 0.5 * cost.weight * sum;
}

double Problem::objective(const double* x) const {
  double f = 0.0;
  for (const QuadraticCost& cost : costs_) f += costValue(cost, x);
  return f;
}

void Problem::objectiveGradient(const double* x, double* gradient) const {
  std::fill(gradient, gradient + variable_count_, 0.0);
  thread_local std::vector<double> r;
  for (const QuadraticCost& cost : costs_) {
    r.assign(cost.targets.begin(), cost.targets.end());
    for (double& v : r) v = -v;
    for (const auto& c : cost.coefficients) r[static_cast<std::size_t>(c.row)] += c.value * x[c.col];
    for (const auto& c : cost.coefficients)
      gradient[c.col] += cost.weight * c.value * r[static_cast<std::size_t>(c.row)];
  }
}

void Problem::constraints(const double* x, double* g) const {
  for (std::size_t b = 0; b < constraints_.size(); ++b) constraints_[b]->values(x, g + constraint_offsets_[b]);
}

void Problem::jacobianValues(const double* x, double* values) const {
  std::fill(values, values + jacobian_.nonZeros(), 0.0);
  SparseWriter writer = SparseWriter::filler(values, jacobian_slots_.data(), false);
  int expected = 0;
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    writer.setRowOffset(constraint_offsets_[b]);
    constraints_[b]->jacobian(x, writer);
    expected += jacobian_counts_[b];
    checkCount("jacobian", writer.count(), expected);
  }
}

void Problem::hessianValues(const double* x, double objective_factor, const double* multipliers,
                            double* values) const {
  std::fill(values, values + hessian_.nonZeros(), 0.0);
  SparseWriter writer = SparseWriter::filler(values, hessian_slots_.data(), true);
  int expected = 0;
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    constraints_[b]->hessian(x, multipliers + constraint_offsets_[b], writer);
    expected += hessian_counts_[b];
    checkCount("hessian", writer.count(), expected);
  }
  for (std::size_t k = 0; k < cost_hessian_.size(); ++k)
    values[hessian_slots_[static_cast<std::size_t>(cost_hessian_first_slot_) + k]] +=
        objective_factor * cost_hessian_[k];
}

void Problem::residuals(const double* x, double* r) const {
  int offset = 0;
  for (const QuadraticCost& cost : costs_) {
    const double scale = std::sqrt(cost.weight);
    double* block = r + offset;
    for (int j = 0; j < cost.residualCount(); ++j) block[j] = -cost.targets[static_cast<std::size_t>(j)];
    for (const auto& c : cost.coefficients) block[c.row] += c.value * x[c.col];
    for (int j = 0; j < cost.residualCount(); ++j) block[j] *= scale;
    offset += cost.residualCount();
  }
}

double Problem::maxViolation(const double* x) const {
  Eigen::VectorXd g(constraint_count_);
  constraints(x, g.data());
  double worst = 0.0;
  for (int r = 0; r < constraint_count_; ++r)
    worst = std::max({worst, g_lower_[r] - g[r], g[r] - g_upper_[r]});
  for (int j = 0; j < variable_count_; ++j) worst = std::max({worst, x_lower_[j] - x[j], x[j] - x_upper_[j]});
  return std::isnan(worst) ? std::numeric_limits<double>::infinity() : worst;
}

std::map<std::string, double> Problem::objectiveTerms(const double* x) const {
  std::map<std::string, double> terms;
  for (const QuadraticCost& cost : costs_) terms[costTermName(cost.term)] += costValue(cost, x);
  return terms;
}

}  // namespace kleg
