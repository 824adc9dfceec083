#include "kleg/core/problem/elastic_start.h"

#include <algorithm>

#include "kleg/core/problem/problem_builder.h"

namespace kleg {
namespace {

/// The block of the stance feet's reach boxes (either model's).
constexpr const char* kReachBlock = "reachability";

void setValues(Eigen::VectorXd& x, const FixedValues& fixed) {
  for (std::size_t k = 0; k < fixed.indices.size(); ++k) x[fixed.indices[k]] = fixed.values[k];
}

}  // namespace

ElasticStart::ElasticStart(const PlanningProblem& pp) {
  const Scenario& s = *pp.scenario;
  const Layout& L = pp.layout;
  if (L.interval_count == 0) return;
  const auto& blocks = pp.problem.constraintBlocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const ConstraintBlock& block = *blocks[b];
    if (block.name() != kReachBlock) continue;
    BlockRows found{b, {}};
    for (int r = 0; r < block.rows(); ++r) {
      const RowMeaning meaning = block.describeRow(r);
      if (meaning.interval != 0 || !s.task.stance_feet.count(meaning.leg)) continue;
      found.rows.push_back({r, block.lower()[r], block.upper()[r]});
    }
    if (found.rows.empty()) continue;
    row_count_ += static_cast<int>(found.rows.size());
    blocks_.push_back(std::move(found));
  }
}

StartSlack ElasticStart::apply(PlanningProblem& pp) {
  StartSlack slack;
  if (blocks_.empty()) return slack;
  const Scenario& s = *pp.scenario;
  // The window's data: the start state and the stance feet's x and y it
  // fixes, each foot's z on the terrain where the contact row puts it.
  const Layout& L = pp.layout;
  x_ = pp.problem.initialGuess();
  setValues(x_, startValues(s, L));
  setValues(x_, stanceValues(s, L));
  for (const auto& [leg, foot] : s.task.stance_feet) {
    if (!L.schedule->inContact(0, leg)) continue;
    const int S = L.footholdIndex(0, leg);
    x_[S + 2] = s.environment.terrain->height(x_[S], x_[S + 1]);
  }
  for (BlockRows& b : blocks_) {
    const ConstraintBlock& block = *pp.problem.constraintBlocks()[b.block];
    g_.resize(block.rows());
    block.values(x_.data(), g_.data());
    bool widen = false;
    for (const Row& row : b.rows) {
      const double value = g_[row.row];
      widen = widen || value < row.lower || value > row.upper;
    }
    if (!widen && !b.widened) continue;
    lower_ = block.lower();
    upper_ = block.upper();
    for (const Row& row : b.rows) {
      const double value = g_[row.row];
      lower_[row.row] = row.lower;
      upper_[row.row] = row.upper;
      const double violation = std::max(row.lower - value, value - row.upper);
      if (violation <= 0.0) continue;
      if (value < row.lower) lower_[row.row] = value - kElasticMargin;
      else upper_[row.row] = value + kElasticMargin;
      slack.largest = std::max(slack.largest, violation);
      ++slack.rows;
    }
    pp.problem.setConstraintBounds(b.block, lower_, upper_);
    b.widened = widen;
  }
  return slack;
}

}  // namespace kleg
