#include "kleg/core/nlp/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kleg/core/nlp/counting_sort.h"

namespace kleg {
namespace {

/// Runs one evaluation of `block`; an exception becomes a failure that names it.
template <typename Evaluate>
EvaluationStatus guarded(const char* what, const ConstraintBlock& block, Evaluate&& evaluate) noexcept {
  const auto threw = [&](const std::string& detail) {
    return EvaluationStatus(EvaluationStatus::Kind::kThrew, std::string(what) + " of block '" + block.name() +
                                                                "' threw" + detail);
  };
  try {
    evaluate();
    return {};
  } catch (const std::exception& e) {
    return threw(std::string(": ") + e.what());
  } catch (...) {
    return threw("");
  }
}

EvaluationStatus countMismatch(const char* what, const ConstraintBlock& block, int emitted, int declared) {
  return EvaluationStatus(EvaluationStatus::Kind::kEntryCount,
                          "block '" + block.name() + "' emitted " + std::to_string(emitted) + " " + what +
                              " entries where its pattern has " + std::to_string(declared));
}

/// The index of the first value that is NaN or infinite; `count` if none is.
int firstNonFinite(const double* values, int count) {
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(values[k])) return k;
  return count;
}

EvaluationStatus notFinite(const std::string& what, double value) {
  return EvaluationStatus(EvaluationStatus::Kind::kNotFinite,
                          what + " is " + (std::isnan(value) ? "NaN" : value > 0 ? "+inf" : "-inf"));
}

}  // namespace

Problem::Problem(std::vector<VariableBlock> variables, std::vector<std::unique_ptr<ConstraintBlock>> constraints,
                 std::vector<QuadraticCost> costs)
    : variables_(std::move(variables)), constraints_(std::move(constraints)), costs_(std::move(costs)) {
  for (const VariableBlock& block : variables_) {
    if (block.offset != variable_count_)
      throw std::logic_error("variable block '" + block.name + "' does not follow the previous block");
    const int element = block.element_size > 0 ? block.element_size : block.size;
    if (element > 0 && block.size % element != 0)
      throw std::logic_error("variable block '" + block.name + "' is not a whole number of its elements");
    for (int start = 0; start < block.size; start += element) elements_.push_back({block.offset + start, element});
    variable_count_ += block.size;
  }
  stages_ = StageMap::unknown(variable_count_);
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
  initial_multipliers_ = Eigen::VectorXd::Zero(constraint_count_);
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
  // The pattern is sorted by row and a block's rows are contiguous: so are its values.
  const std::vector<int> row_start = rowStarts(jacobian_, constraint_count_);
  for (const int offset : constraint_offsets_) jacobian_block_start_.push_back(row_start[offset]);
  jacobian_block_start_.push_back(jacobian_.nonZeros());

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
    const KeyGroups rows = groupByKey(cost.coefficients.size(), cost.residualCount(),
                                      [&](std::size_t k) { return cost.coefficients[k].row; });
    for (std::size_t r = 0; r + 1 < rows.starts.size(); ++r) {
      const int* const row = rows.order.data() + rows.starts[r];
      const int size = rows.starts[r + 1] - rows.starts[r];
      for (int p = 0; p < size; ++p) {
        const QuadraticCost::Coefficient& a = cost.coefficients[static_cast<std::size_t>(row[p])];
        for (int q = 0; q <= p; ++q) {
          const QuadraticCost::Coefficient& b = cost.coefficients[static_cast<std::size_t>(row[q])];
          recorded.emplace_back(std::max(a.col, b.col), std::min(a.col, b.col));
          cost_hessian_.push_back(cost.weight * a.value * b.value);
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

void Problem::setStages(StageMap stages) {
  if (stages.stage_count < 1 || stages.spans.size() != static_cast<std::size_t>(variable_count_))
    throw std::invalid_argument("a stage map must name a stage for each of the " + std::to_string(variable_count_) +
                                " variables");
  for (const StageSpan& span : stages.spans)
    if (span.first < 0 || span.last < span.first || span.last >= stages.stage_count)
      throw std::invalid_argument("a stage span lies outside the " + std::to_string(stages.stage_count) + " stages");
  stages_ = std::move(stages);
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

void Problem::setInitialGuess(const Eigen::VectorXd& x) {
  if (x.size() != variable_count_)
    throw std::invalid_argument("an initial guess of " + std::to_string(x.size()) + " values for " +
                                std::to_string(variable_count_) + " variables");
  initial_ = x;
  initial_multipliers_.setZero();
}

void Problem::setInitialMultipliers(const Eigen::VectorXd& y) {
  if (y.size() != constraint_count_)
    throw std::invalid_argument("initial multipliers of " + std::to_string(y.size()) + " values for " +
                                std::to_string(constraint_count_) + " rows");
  initial_multipliers_ = y;
}

void Problem::setLinearCost(const Eigen::VectorXd& c) {
  if (c.size() != variable_count_)
    throw std::invalid_argument("a linear cost of " + std::to_string(c.size()) + " coefficients for " +
                                std::to_string(variable_count_) + " variables");
  linear_ = c;
}

void Problem::setConstraintBounds(std::size_t block, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (block >= constraints_.size() || lower.size() != constraints_[block]->rows() || upper.size() != lower.size())
    throw std::invalid_argument("new bounds that do not fit constraint block " + std::to_string(block));
  constraints_[block]->replaceBounds(lower, upper);
  g_lower_.segment(constraint_offsets_[block], lower.size()) = lower;
  g_upper_.segment(constraint_offsets_[block], upper.size()) = upper;
}

void Problem::setCostTargets(std::size_t cost, const std::vector<double>& targets) {
  if (cost >= costs_.size() || targets.size() != costs_[cost].targets.size())
    throw std::invalid_argument("new targets that do not fit cost block " + std::to_string(cost));
  costs_[cost].targets = targets;
}

std::size_t Problem::variableBlockOf(int index) const {
  const auto after = std::upper_bound(variables_.begin(), variables_.end(), index,
                                      [](int j, const VariableBlock& block) { return j < block.offset; });
  return static_cast<std::size_t>(after - variables_.begin()) - 1;
}

std::size_t Problem::variableElementOf(int index) const {
  const auto after = std::upper_bound(elements_.begin(), elements_.end(), index,
                                      [](int j, const VariableRange& element) { return j < element.offset; });
  return static_cast<std::size_t>(after - elements_.begin()) - 1;
}

std::size_t Problem::constraintBlockOf(int row) const {
  const auto after = std::upper_bound(constraint_offsets_.begin(), constraint_offsets_.end(), row);
  return static_cast<std::size_t>(after - constraint_offsets_.begin()) - 1;
}

std::string Problem::variableName(int index) const {
  const VariableBlock& block = variables_[variableBlockOf(index)];
  return block.name + "[" + std::to_string(index - block.offset) + "]";
}

EvaluationStatus Problem::objective(const double* x, double* f) const {
  *f = 0.0;
  for (const QuadraticCost& cost : costs_) {
    const double value = costValue(cost, x);
    if (!std::isfinite(value)) return notFinite("cost '" + cost.name + "'", value);
    *f += value;
  }
  if (linear_.size() > 0) {
    const double value = linear_.dot(Eigen::Map<const Eigen::VectorXd>(x, variable_count_));
    if (!std::isfinite(value)) return notFinite("the linear cost", value);
    *f += value;
  }
  return {};
}

double Problem::objective(const double* x) const {
  double f = 0.0;
  return objective(x, &f) ? f : std::numeric_limits<double>::quiet_NaN();
}

EvaluationStatus Problem::objectiveGradient(const double* x, double* gradient) const {
  std::fill(gradient, gradient + variable_count_, 0.0);
  thread_local std::vector<double> r;
  for (const QuadraticCost& cost : costs_) {
    r.assign(cost.targets.begin(), cost.targets.end());
    for (double& v : r) v = -v;
    for (const auto& c : cost.coefficients) r[static_cast<std::size_t>(c.row)] += c.value * x[c.col];
    for (const auto& c : cost.coefficients)
      gradient[c.col] += cost.weight * c.value * r[static_cast<std::size_t>(c.row)];
  }
  for (int j = 0; j < linear_.size(); ++j) gradient[j] += linear_[j];
  const int bad = firstNonFinite(gradient, variable_count_);
  if (bad < variable_count_) return notFinite("the objective gradient at " + variableName(bad), gradient[bad]);
  return {};
}

EvaluationStatus Problem::constraints(const double* x, double* g) const {
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    const ConstraintBlock& block = *constraints_[b];
    double* rows = g + constraint_offsets_[b];
    EvaluationStatus status = guarded("the values", block, [&] { block.values(x, rows); });
    if (!status) return status;
    const int bad = firstNonFinite(rows, block.rows());
    if (bad < block.rows())
      return notFinite("row " + std::to_string(bad) + " of block '" + block.name() + "'", rows[bad]);
  }
  return {};
}

EvaluationStatus Problem::jacobianValues(const double* x, double* values, JacobianPart part) const {
  const auto written = [&](std::size_t b) { return part == JacobianPart::kAll || hessian_counts_[b] > 0; };
  int first = 0;  // block b's first entry among all the blocks emit
  for (std::size_t b = 0; b < constraints_.size(); first += jacobian_counts_[b], ++b) {
    if (!written(b)) continue;
    const ConstraintBlock& block = *constraints_[b];
    std::fill(values + jacobian_block_start_[b], values + jacobian_block_start_[b + 1], 0.0);
    SparseWriter writer = SparseWriter::filler(values, jacobian_slots_.data() + first, false);
    writer.setRowOffset(constraint_offsets_[b]);
    writer.limitEntries(jacobian_counts_[b]);
    EvaluationStatus status = guarded("the Jacobian", block, [&] { block.jacobian(x, writer); });
    if (!status) return status;
    if (writer.count() != jacobian_counts_[b]) return countMismatch("Jacobian", block, writer.count(), jacobian_counts_[b]);
  }
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    if (!written(b)) continue;
    const int begin = jacobian_block_start_[b], end = jacobian_block_start_[b + 1];
    const int bad = begin + firstNonFinite(values + begin, end - begin);
    if (bad < end)
      return notFinite("the Jacobian of block '" + constraints_[b]->name() + "' in " +
                           variableName(jacobian_.cols[static_cast<std::size_t>(bad)]),
                       values[bad]);
  }
  return {};
}

bool Problem::hasLinearBlocks() const {
  return std::find(hessian_counts_.begin(), hessian_counts_.end(), 0) != hessian_counts_.end();
}

EvaluationStatus Problem::hessianValues(const double* x, double objective_factor, const double* multipliers,
                                        double* values) const {
  std::fill(values, values + hessian_.nonZeros(), 0.0);
  SparseWriter writer = SparseWriter::filler(values, hessian_slots_.data(), true);
  int expected = 0;
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    const ConstraintBlock& block = *constraints_[b];
    const int before = expected;
    expected += hessian_counts_[b];
    writer.limitEntries(expected);
    EvaluationStatus status =
        guarded("the Hessian", block, [&] { block.hessian(x, multipliers + constraint_offsets_[b], writer); });
    if (!status) return status;
    if (writer.count() != expected)
      return countMismatch("Hessian", block, writer.count() - before, expected - before);
  }
  for (std::size_t k = 0; k < cost_hessian_.size(); ++k)
    values[hessian_slots_[static_cast<std::size_t>(cost_hessian_first_slot_) + k]] +=
        objective_factor * cost_hessian_[k];
  // Entries sum several blocks, so a bad one is named by its variables.
  const int bad = firstNonFinite(values, hessian_.nonZeros());
  if (bad < hessian_.nonZeros())
    return notFinite("the Hessian of the Lagrangian in (" + variableName(hessian_.rows[static_cast<std::size_t>(bad)]) +
                         ", " + variableName(hessian_.cols[static_cast<std::size_t>(bad)]) + ")",
                     values[bad]);
  return {};
}

EvaluationStatus Problem::residuals(const double* x, double* r) const {
  int offset = 0;
  for (const QuadraticCost& cost : costs_) {
    const double scale = std::sqrt(cost.weight);
    double* block = r + offset;
    for (int j = 0; j < cost.residualCount(); ++j) block[j] = -cost.targets[static_cast<std::size_t>(j)];
    for (const auto& c : cost.coefficients) block[c.row] += c.value * x[c.col];
    for (int j = 0; j < cost.residualCount(); ++j) block[j] *= scale;
    const int bad = firstNonFinite(block, cost.residualCount());
    if (bad < cost.residualCount())
      return notFinite("residual " + std::to_string(bad) + " of cost '" + cost.name + "'", block[bad]);
    offset += cost.residualCount();
  }
  return {};
}

double Problem::maxViolation(const double* x) const {
  Eigen::VectorXd g(constraint_count_);
  if (!constraints(x, g.data())) return std::numeric_limits<double>::infinity();
  return maxViolation(x, g.data());
}

double Problem::maxViolation(const double* x, const double* g) const {
  double worst = 0.0;
  for (int r = 0; r < constraint_count_; ++r)
    worst = std::max({worst, g_lower_[r] - g[r], g[r] - g_upper_[r]});
  for (int j = 0; j < variable_count_; ++j) worst = std::max({worst, x_lower_[j] - x[j], x[j] - x_upper_[j]});
  return std::isnan(worst) ? std::numeric_limits<double>::infinity() : worst;
}

Eigen::VectorXd Problem::rowViolations(const double* x) const {
  Eigen::VectorXd violation(constraint_count_);
  for (std::size_t b = 0; b < constraints_.size(); ++b) {
    const ConstraintBlock& block = *constraints_[b];
    const int offset = constraint_offsets_[b];
    double* rows = violation.data() + offset;
    if (!guarded("the values", block, [&] { block.values(x, rows); })) {
      violation.segment(offset, block.rows()).setConstant(std::numeric_limits<double>::infinity());
      continue;
    }
    for (int r = 0; r < block.rows(); ++r) {
      const double g = rows[r];
      rows[r] = std::isfinite(g) ? std::max({0.0, g_lower_[offset + r] - g, g - g_upper_[offset + r]})
                                 : std::numeric_limits<double>::infinity();
    }
  }
  return violation;
}

std::map<std::string, double> Problem::objectiveTerms(const double* x) const {
  std::map<std::string, double> terms;
  for (const QuadraticCost& cost : costs_) terms[costTermName(cost.term)] += costValue(cost, x);
  return terms;
}

}  // namespace kleg
