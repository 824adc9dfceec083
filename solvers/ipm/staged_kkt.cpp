#include "kleg/solvers/ipm/staged_kkt.h"

#include <cmath>

#include "kleg/solvers/ipm/stage_analysis.h"

namespace kleg {
namespace {

// The split fronts are taken where they cost less than this share of the
// condensed fronts' multiply-adds.
constexpr double kSplitShare = 0.8;

bool hasFiniteBound(const Problem& problem, int j) {
  return std::isfinite(problem.variableLower()[j]) || std::isfinite(problem.variableUpper()[j]);
}

}  // namespace

StagedKkt::StagedKkt(const Problem& problem, const std::vector<char>& fixed, FrontForm form)
    : diagonal_columns_(kleg::diagonalColumns(problem, fixed)),
      layout_(analyseStages(problem, leftOutOfFronts(fixed, diagonal_columns_))),
      condensed_(layout_),
      jacobian_pattern_(problem.jacobianPattern()),
      hessian_pattern_(problem.hessianPattern()),
      stage_map_(problem.stages()),
      fixed_(fixed),
      constraint_count_(problem.constraintCount()),
      variable_count_(problem.variableCount()) {
  bounded_.resize(static_cast<std::size_t>(variable_count_));
  for (int j = 0; j < variable_count_; ++j) bounded_[j] = hasFiniteBound(problem, j);
  jacobian_order_ = JacobianOrder(problem.jacobianPattern(), constraint_count_, variable_count_, fixed);
  if (form == FrontForm::kCondensed) return;
  split_ = SplitFronts(layout_, form == FrontForm::kSplit ? HUGE_VAL : kSplitShare * condensed_.operations());
}

bool StagedKkt::madeFor(const Problem& problem, const std::vector<char>& fixed) const {
  const auto same = [](const SparsityPattern& a, const SparsityPattern& b) { return a.rows == b.rows && a.cols == b.cols; };
  const StageMap& map = problem.stages();
  if (problem.variableCount() != variable_count_ || problem.constraintCount() != constraint_count_ ||
      map.stage_count != stage_map_.stage_count || fixed != fixed_ || !same(problem.jacobianPattern(), jacobian_pattern_) ||
      !same(problem.hessianPattern(), hessian_pattern_) || map.spans.size() != stage_map_.spans.size())
    return false;
  for (std::size_t j = 0; j < map.spans.size(); ++j)
    if (map.spans[j].first != stage_map_.spans[j].first || map.spans[j].last != stage_map_.spans[j].last) return false;
  for (int j = 0; j < variable_count_; ++j)
    if (hasFiniteBound(problem, j) != static_cast<bool>(bounded_[j])) return false;
  return true;
}

int StagedKkt::widestFront() const { return layout_.widestFront(); }

std::size_t StagedKkt::bytes() const {
  std::size_t values = 0, indices = 0;
  for (const FrontVariables& front : layout_.fronts) {
    const auto p = static_cast<std::size_t>(front.pivots), r = static_cast<std::size_t>(front.handed);
    values += (p + r) * p + r * r;
    indices += front.variables.size() + front.next.size() + r * (r + 1) / 2;
  }
  if (!split_.empty()) values *= 2, indices *= 2;
  indices += 3 * diagonal_columns_.size();
  for (const std::vector<int>* v : {&layout_.row_start, &layout_.row_entry, &layout_.row_position,
                                    &layout_.rows_by_front, &layout_.hessian_by_front, &layout_.pivot_front,
                                    &layout_.pivot_position, &jacobian_pattern_.rows, &jacobian_pattern_.cols,
                                    &hessian_pattern_.rows, &hessian_pattern_.cols, &jacobian_order_.row_start,
                                    &jacobian_order_.row_entry, &jacobian_order_.column_start,
                                    &jacobian_order_.column_entry, &jacobian_order_.column_row})
    indices += v->size();
  indices += 2 * layout_.hessian_positions.size();
  return values * sizeof(double) + indices * sizeof(int);
}

bool StagedKkt::factor(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                       const Eigen::VectorXd& row_weight) {
  // The split fronts need their blocks of pivots positive definite on their
  // own; where one is not, the condensed fronts decide M's inertia.
  split_factored_ = !split_.empty() && split_.factor(layout_, hessian, jacobian, diagonal, row_weight);
  return split_factored_ || condensed_.factor(layout_, hessian, jacobian, diagonal, row_weight);
}

void StagedKkt::solve(Eigen::VectorXd& b) {
  if (split_factored_) split_.solve(layout_, b, nullptr, nullptr);
  else condensed_.solve(layout_, b);
}

void StagedKkt::solve(Eigen::VectorXd& b, const Eigen::VectorXd& c, Eigen::VectorXd& y) {
  if (split_factored_) split_.solve(layout_, b, &c, &y);
  else condensed_.solve(layout_, b);
}

}  // namespace kleg
