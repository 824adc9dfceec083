#include "kleg/core/nlp/derivative_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <utility>

namespace kleg {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Entries = std::vector<std::pair<int, int>>;
/// (row, col) → value, duplicates summed.
using SparseValues = std::map<std::pair<int, int>, double>;

/// The worst entry at one point: the largest |analytic − numeric| and the
/// largest |numeric|, which scales it.
class ErrorAtPoint {
 public:
  void compare(int row, int col, double analytic, double numeric) {
    double difference = std::abs(analytic - numeric);
    if (!std::isfinite(difference)) difference = std::numeric_limits<double>::infinity();
    if (std::isfinite(numeric)) largest_numeric_ = std::max(largest_numeric_, std::abs(numeric));
    if (worst_.row < 0 || difference > largest_difference_) {
      largest_difference_ = difference;
      worst_.analytic = analytic;
      worst_.numeric = numeric;
      worst_.row = row;
      worst_.variable = col;
    }
  }
  /// Keeps this point's error in `overall` if it is the larger.
  void fold(int point, DerivativeError& overall) const {
    if (worst_.row < 0) return;
    DerivativeError here = worst_;
    here.relative = largest_difference_ / (1.0 + largest_numeric_);
    here.point = point;
    if (overall.row < 0 || here.relative > overall.relative) overall = here;
  }

 private:
  DerivativeError worst_;
  double largest_difference_ = 0.0;
  double largest_numeric_ = 0.0;
};

/// The entries `emit` writes and their values, summed per (row, col).
template <typename Emit>
SparseValues sparseValues(bool lower, Emit emit) {
  Entries entries;
  SparseWriter recorder = SparseWriter::recorder(&entries, lower);
  emit(recorder);
  std::vector<int> slots(entries.size());
  std::iota(slots.begin(), slots.end(), 0);
  std::vector<double> values(entries.size(), 0.0);
  SparseWriter filler = SparseWriter::filler(values.data(), slots.data(), lower);
  emit(filler);
  SparseValues summed;
  for (std::size_t k = 0; k < entries.size(); ++k) summed[entries[k]] += values[k];
  return summed;
}

SparseValues blockJacobian(const ConstraintBlock& block, const Eigen::VectorXd& x) {
  return sparseValues(false, [&](SparseWriter& w) { block.jacobian(x.data(), w); });
}

/// The columns `values` has entries in, sorted.
std::vector<int> columnsOf(const SparseValues& values) {
  std::vector<int> columns;
  for (const auto& entry : values) columns.push_back(entry.first.second);
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  return columns;
}

/// Per column, its (row, value) entries.
std::vector<std::vector<std::pair<int, double>>> byColumn(const SparseValues& values, int columns) {
  std::vector<std::vector<std::pair<int, double>>> out(static_cast<std::size_t>(columns));
  for (const auto& [at, value] : values) out[static_cast<std::size_t>(at.second)].emplace_back(at.first, value);
  return out;
}

/// Column j of a derivative by central differences: (f(x + h e_j) − f(x − h e_j)) / 2h.
template <typename F>
Eigen::VectorXd centralDifference(const F& f, Eigen::VectorXd& x, int j, double h) {
  const double saved = x[j];
  x[j] = saved + h;
  const Eigen::VectorXd plus = f(x);
  x[j] = saved - h;
  const Eigen::VectorXd minus = f(x);
  x[j] = saved;
  return (plus - minus) / (2.0 * h);
}

/// ∂g/∂x of one block against the differences of its values, over every
/// column of x, so that an entry the pattern leaves out is found too.
void checkJacobian(const ConstraintBlock& block, Eigen::VectorXd x, double h, int point, DerivativeError& error) {
  const int n = static_cast<int>(x.size());
  const auto columns = byColumn(blockJacobian(block, x), n);
  const auto values = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd g(block.rows());
    block.values(at.data(), g.data());
    return g;
  };
  ErrorAtPoint here;
  Eigen::VectorXd analytic(block.rows());
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd numeric = centralDifference(values, x, j, h);
    analytic.setZero();
    for (const auto& [row, value] : columns[static_cast<std::size_t>(j)]) analytic[row] += value;
    for (int r = 0; r < block.rows(); ++r)
      if (numeric[r] != 0.0 || analytic[r] != 0.0) here.compare(r, j, analytic[r], numeric[r]);
  }
  here.fold(point, error);
}

/// Σ λ_r ∇²g_r against the differences of λᵀ ∂g/∂x, over the columns the
/// Jacobian has (a row's Hessian is zero in any other).
void checkHessian(const ConstraintBlock& block, Eigen::VectorXd x, const Eigen::VectorXd& lambda, double h, int point,
                  DerivativeError& error) {
  const int n = static_cast<int>(x.size());
  const SparseValues hessian =
      sparseValues(true, [&](SparseWriter& w) { block.hessian(x.data(), lambda.data(), w); });
  const std::vector<int> columns = columnsOf(blockJacobian(block, x));
  const auto weighted = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    for (const auto& [entry, value] : blockJacobian(block, at)) v[entry.second] += lambda[entry.first] * value;
    return v;
  };
  const auto analyticAt = [&](int r, int c) {
    const auto found = hessian.find({std::max(r, c), std::min(r, c)});
    return found == hessian.end() ? 0.0 : found->second;
  };
  ErrorAtPoint here;
  for (const int j : columns) {
    const Eigen::VectorXd numeric = centralDifference(weighted, x, j, h);
    for (const int k : columns)
      if (const double analytic = analyticAt(k, j); numeric[k] != 0.0 || analytic != 0.0)
        here.compare(k, j, analytic, numeric[k]);
  }
  // An entry outside the Jacobian's columns: its central difference is zero.
  for (const auto& [entry, value] : hessian)
    if (!std::binary_search(columns.begin(), columns.end(), entry.first) ||
        !std::binary_search(columns.begin(), columns.end(), entry.second))
      here.compare(entry.first, entry.second, value, 0.0);
  here.fold(point, error);
}

/// ∇f and ∇²f of the objective against the differences of f and of ∇f.
void checkObjective(const Problem& problem, Eigen::VectorXd x, double h, int point, BlockDerivativeCheck& check) {
  const int n = problem.variableCount();
  // Where an evaluation fails its values are NaN, which the comparison reports.
  const auto grad = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd g(n);
    if (!problem.objectiveGradient(at.data(), g.data()).ok()) g.setConstant(kNaN);
    return g;
  };
  const Eigen::VectorXd gradient = grad(x);
  ErrorAtPoint first;
  const auto f = [&](const Eigen::VectorXd& at) { return Eigen::VectorXd::Constant(1, problem.objective(at.data())); };
  for (int j = 0; j < n; ++j) first.compare(0, j, gradient[j], centralDifference(f, x, j, h)[0]);
  first.fold(point, check.jacobian);

  const SparsityPattern& pattern = problem.hessianPattern();
  std::vector<double> values(static_cast<std::size_t>(pattern.nonZeros()));
  const Eigen::VectorXd no_multipliers = Eigen::VectorXd::Zero(problem.constraintCount());
  if (!problem.hessianValues(x.data(), 1.0, no_multipliers.data(), values.data()).ok())
    std::fill(values.begin(), values.end(), kNaN);
  // Column j of the symmetric matrix from its lower triangle.
  std::vector<std::vector<std::pair<int, double>>> columns(static_cast<std::size_t>(n));
  for (int k = 0; k < pattern.nonZeros(); ++k) {
    const auto e = static_cast<std::size_t>(k);
    const int r = pattern.rows[e], c = pattern.cols[e];
    columns[static_cast<std::size_t>(c)].emplace_back(r, values[e]);
    if (r != c) columns[static_cast<std::size_t>(r)].emplace_back(c, values[e]);
  }
  ErrorAtPoint second;
  Eigen::VectorXd analytic(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd numeric = centralDifference(grad, x, j, h);
    analytic.setZero();
    for (const auto& [row, value] : columns[static_cast<std::size_t>(j)]) analytic[row] += value;
    for (int k = 0; k < n; ++k)
      if (numeric[k] != 0.0 || analytic[k] != 0.0) second.compare(k, j, analytic[k], numeric[k]);
  }
  second.fold(point, check.hessian);
}

/// The initial guess, then points uniform in x₀ ± spread (1 + |x₀|) within the bounds.
std::vector<Eigen::VectorXd> checkPoints(const Problem& problem, const DerivativeCheckOptions& options,
                                         std::mt19937& rng) {
  std::vector<Eigen::VectorXd> points{problem.initialGuess()};
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int p = 0; p < options.random_points; ++p) {
    Eigen::VectorXd x = problem.initialGuess();
    for (int j = 0; j < x.size(); ++j) {
      x[j] += options.spread * (1.0 + std::abs(x[j])) * unit(rng);
      x[j] = std::min(std::max(x[j], problem.variableLower()[j]), problem.variableUpper()[j]);
    }
    points.push_back(x);
  }
  return points;
}

}  // namespace

void DerivativeCheckOptions::validate() const {
  if (!(step > 0.0 && step < 1.0)) throw std::invalid_argument("step: must lie in (0, 1)");
  if (random_points < 0) throw std::invalid_argument("random_points: must not be negative");
  if (!(spread >= 0.0 && std::isfinite(spread))) throw std::invalid_argument("spread: must be finite, not negative");
  if (!(tolerance > 0.0)) throw std::invalid_argument("tolerance: must be positive");
}

const BlockDerivativeCheck* DerivativeCheckReport::worst() const {
  const BlockDerivativeCheck* worst = nullptr;
  const auto error = [](const BlockDerivativeCheck& b) { return std::max(b.jacobian.relative, b.hessian.relative); };
  for (const BlockDerivativeCheck& b : blocks)
    if (worst == nullptr || error(b) > error(*worst)) worst = &b;
  return worst;
}

bool DerivativeCheckReport::passed() const {
  for (const BlockDerivativeCheck& b : blocks)
    if (!(b.jacobian.relative <= options.tolerance && b.hessian.relative <= options.tolerance)) return false;
  return true;
}

DerivativeCheckReport checkDerivatives(const Problem& problem, const DerivativeCheckOptions& options) {
  options.validate();
  DerivativeCheckReport report;
  report.options = options;
  std::mt19937 rng(options.seed);
  const std::vector<Eigen::VectorXd> points = checkPoints(problem, options, rng);
  report.points = static_cast<int>(points.size());
  const auto& blocks = problem.constraintBlocks();
  for (std::size_t b = 0; b < blocks.size(); ++b)
    report.blocks.push_back({blocks[b]->name(), b, blocks[b]->rows(), {}, {}});
  report.blocks.push_back({kObjectiveName, 0, 1, {}, {}});

  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const int point = static_cast<int>(p);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      Eigen::VectorXd lambda(blocks[b]->rows());
      for (int r = 0; r < lambda.size(); ++r) lambda[r] = unit(rng);
      checkJacobian(*blocks[b], points[p], options.step, point, report.blocks[b].jacobian);
      checkHessian(*blocks[b], points[p], lambda, options.step, point, report.blocks[b].hessian);
    }
    checkObjective(problem, points[p], options.step, point, report.blocks.back());
  }
  return report;
}

}  // namespace kleg
