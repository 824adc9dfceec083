#include "kleg/solvers/ipm/stage_analysis.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <utility>

namespace kleg {
namespace {

constexpr int kCoupling = -1;
constexpr int kFixed = -2;

/// The steps of analyseStages, run in the order declared; each decides one
/// thing from what the ones before decided.
class StageAnalysis {
 public:
  StageAnalysis(const Problem& problem, const std::vector<char>& fixed);
  FrontLayout take() { return std::move(layout_); }

 private:
  void assignStages(const StageMap& map, const std::vector<char>& fixed);
  void groupRowEntries();
  void coupleDistantStages();
  void assignFrontsByStage();
  void assignFrontsByCoupling();
  void orderPivots();
  void groupByFront();
  void placeEntries();
  void findHandedPositions();

  template <typename Visit>
  void forEachColumn(int r, Visit&& visit) const {
    for (int e = layout_.row_start[r]; e < layout_.row_start[r + 1]; ++e) visit(jac_.cols[layout_.row_entry[e]]);
  }
  /// Coupling variable j is used in `front`: its range of fronts covers it.
  void live(int j, int front) {
    lo_[j] = std::min(lo_[j], front);
    hi_[j] = std::max(hi_[j], front);
  }
  /// where_[j] = position of j in front s, for the variables of front s.
  void enter(int s);
  void leave(int s);

  const SparsityPattern& jac_;
  const SparsityPattern& hes_;
  const int n_, m_, stages_;
  std::vector<int> stage_;                      // per variable: its stage, kCoupling or kFixed
  std::vector<int> lo_, hi_;                    // per coupling variable: its fronts (hi_ −1: none)
  std::vector<int> row_front_, hessian_front_;  // per row, per Hessian entry: its front; −1: none
  std::vector<int> where_;
  FrontLayout layout_;
};

StageAnalysis::StageAnalysis(const Problem& problem, const std::vector<char>& fixed)
    : jac_(problem.jacobianPattern()),
      hes_(problem.hessianPattern()),
      n_(problem.variableCount()),
      m_(problem.constraintCount()),
      stages_(problem.stages().stage_count) {
  layout_.variable_count = n_;
  assignStages(problem.stages(), fixed);
  groupRowEntries();
  coupleDistantStages();
  assignFrontsByStage();
  assignFrontsByCoupling();
  orderPivots();
  groupByFront();
  placeEntries();
  findHandedPositions();
}

// Each variable's stage: the one it belongs to, coupling, or fixed.
void StageAnalysis::assignStages(const StageMap& map, const std::vector<char>& fixed) {
  stage_.resize(static_cast<std::size_t>(n_));
  for (int j = 0; j < n_; ++j) {
    const StageSpan& span = map.spans[static_cast<std::size_t>(j)];
    stage_[j] = fixed[j] ? kFixed : span.coupling() ? kCoupling : span.first;
  }
}

// Jacobian entries grouped by row, fixed columns left out.
void StageAnalysis::groupRowEntries() {
  std::vector<int>& start = layout_.row_start;
  start.assign(static_cast<std::size_t>(m_) + 1, 0);
  for (int k = 0; k < jac_.nonZeros(); ++k)
    if (stage_[jac_.cols[k]] != kFixed) ++start[jac_.rows[k] + 1];
  for (int r = 0; r < m_; ++r) start[r + 1] += start[r];
  layout_.row_entry.assign(static_cast<std::size_t>(start[m_]), 0);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < jac_.nonZeros(); ++k)
    if (stage_[jac_.cols[k]] != kFixed) layout_.row_entry[fill[jac_.rows[k]]++] = k;
}

// A row or Hessian entry joins neighbouring stages at most: the variables
// of earlier stages it touches become coupling variables.
void StageAnalysis::coupleDistantStages() {
  for (int r = 0; r < m_; ++r) {
    int hi = -1;
    forEachColumn(r, [&](int j) { hi = std::max(hi, stage_[j]); });
    forEachColumn(r, [&](int j) {
      if (stage_[j] >= 0 && stage_[j] < hi - 1) stage_[j] = kCoupling;
    });
  }
  for (int k = 0; k < hes_.nonZeros(); ++k) {
    int& a = stage_[hes_.rows[k]];
    int& b = stage_[hes_.cols[k]];
    if (a >= 0 && b >= 0 && std::abs(a - b) > 1) (a < b ? a : b) = kCoupling;
  }
}

// A row or Hessian entry touching a stage's variable is assembled in the
// front of the first stage it touches; the coupling variables it touches
// live there.
void StageAnalysis::assignFrontsByStage() {
  lo_.assign(static_cast<std::size_t>(n_), INT_MAX);
  hi_.assign(static_cast<std::size_t>(n_), -1);
  row_front_.assign(static_cast<std::size_t>(m_), -1);
  hessian_front_.assign(static_cast<std::size_t>(hes_.nonZeros()), -1);
  for (int r = 0; r < m_; ++r) {
    int first = INT_MAX;
    forEachColumn(r, [&](int j) {
      if (stage_[j] >= 0) first = std::min(first, stage_[j]);
    });
    if (first == INT_MAX) continue;
    row_front_[r] = first;
    forEachColumn(r, [&](int j) {
      if (stage_[j] == kCoupling) live(j, first);
    });
  }
  for (int k = 0; k < hes_.nonZeros(); ++k) {
    const int a = hes_.rows[k], b = hes_.cols[k];
    if (stage_[a] == kFixed || stage_[b] == kFixed) continue;
    if (stage_[a] >= 0 || stage_[b] >= 0) {
      const int first = std::min(stage_[a] >= 0 ? stage_[a] : INT_MAX, stage_[b] >= 0 ? stage_[b] : INT_MAX);
      hessian_front_[k] = first;
      if (stage_[a] == kCoupling) live(a, first);
      if (stage_[b] == kCoupling) live(b, first);
    }
  }
}

// One touching coupling variables only is assembled in the latest first
// front of theirs, which they then live in; one nothing touches lives in
// front 0.
void StageAnalysis::assignFrontsByCoupling() {
  const auto commonFront = [&](auto&& each) {
    int front = 0;
    each([&](int j) {
      if (hi_[j] >= 0) front = std::max(front, lo_[j]);
    });
    each([&](int j) { live(j, front); });
    return front;
  };
  for (int r = 0; r < m_; ++r) {
    if (row_front_[r] >= 0 || layout_.rowEntries(r) == 0) continue;
    row_front_[r] = commonFront([&](auto&& visit) { forEachColumn(r, visit); });
  }
  for (int k = 0; k < hes_.nonZeros(); ++k) {
    const int a = hes_.rows[k], b = hes_.cols[k];
    if (hessian_front_[k] >= 0 || stage_[a] == kFixed || stage_[b] == kFixed) continue;
    hessian_front_[k] = commonFront([&](auto&& visit) {
      visit(a);
      visit(b);
    });
  }
  for (int j = 0; j < n_; ++j)
    if (stage_[j] == kCoupling) {
      ++layout_.coupling_count;
      if (hi_[j] < 0) lo_[j] = hi_[j] = 0;
    }
}

// The variables of front s: [stage s, couplings ending at s | the variables
// of stage s + 1 its rows and Hessian entries touch, couplings going on].
void StageAnalysis::orderPivots() {
  std::vector<std::vector<int>> in_stage(static_cast<std::size_t>(stages_)), ending(static_cast<std::size_t>(stages_)),
      going_on(static_cast<std::size_t>(stages_));
  for (int j = 0; j < n_; ++j) {
    if (stage_[j] >= 0) in_stage[stage_[j]].push_back(j);
    if (stage_[j] != kCoupling) continue;
    ending[hi_[j]].push_back(j);
    for (int s = lo_[j]; s < hi_[j]; ++s) going_on[s].push_back(j);
  }
  // The other variables of stage s + 1 meet stage s nowhere.
  std::vector<int> touched_by(static_cast<std::size_t>(n_), -1);
  const auto touch = [&](int j, int front) {
    if (stage_[j] == front + 1) touched_by[j] = front;
  };
  for (int r = 0; r < m_; ++r)
    if (row_front_[r] >= 0) forEachColumn(r, [&](int j) { touch(j, row_front_[r]); });
  for (int k = 0; k < hes_.nonZeros(); ++k)
    if (hessian_front_[k] >= 0) {
      touch(hes_.rows[k], hessian_front_[k]);
      touch(hes_.cols[k], hessian_front_[k]);
    }
  layout_.fronts.resize(static_cast<std::size_t>(stages_));
  layout_.pivot_front.assign(static_cast<std::size_t>(n_), -1);
  layout_.pivot_position.assign(static_cast<std::size_t>(n_), -1);
  for (int s = 0; s < stages_; ++s) {
    FrontVariables& f = layout_.fronts[s];
    f.variables = in_stage[s];
    f.variables.insert(f.variables.end(), ending[s].begin(), ending[s].end());
    f.pivots = static_cast<int>(f.variables.size());
    if (s + 1 < stages_)
      for (int j : in_stage[s + 1])
        if (touched_by[j] == s) f.variables.push_back(j);
    f.variables.insert(f.variables.end(), going_on[s].begin(), going_on[s].end());
    f.handed = static_cast<int>(f.variables.size()) - f.pivots;
    for (int i = 0; i < f.pivots; ++i) {
      layout_.pivot_front[f.variables[i]] = s;
      layout_.pivot_position[f.variables[i]] = i;
    }
  }
}

// The rows and Hessian entries in the order of their fronts.
void StageAnalysis::groupByFront() {
  std::vector<std::vector<int>> rows_at(static_cast<std::size_t>(stages_)), hessian_at(static_cast<std::size_t>(stages_));
  for (int r = 0; r < m_; ++r)
    if (row_front_[r] >= 0) rows_at[row_front_[r]].push_back(r);
  for (int k = 0; k < hes_.nonZeros(); ++k)
    if (hessian_front_[k] >= 0) hessian_at[hessian_front_[k]].push_back(k);
  layout_.front_rows.assign(1, 0);
  layout_.front_hessian.assign(1, 0);
  for (int s = 0; s < stages_; ++s) {
    layout_.rows_by_front.insert(layout_.rows_by_front.end(), rows_at[s].begin(), rows_at[s].end());
    layout_.hessian_by_front.insert(layout_.hessian_by_front.end(), hessian_at[s].begin(), hessian_at[s].end());
    layout_.front_rows.push_back(static_cast<int>(layout_.rows_by_front.size()));
    layout_.front_hessian.push_back(static_cast<int>(layout_.hessian_by_front.size()));
  }
}

// The position of each Jacobian and Hessian entry in its front, a row's
// entries sorted by it, so that each pair lands below the diagonal as it comes.
void StageAnalysis::placeEntries() {
  FrontLayout& l = layout_;
  std::vector<int> entry_position(static_cast<std::size_t>(jac_.nonZeros()), -1);
  l.hessian_positions.resize(l.hessian_by_front.size());
  where_.assign(static_cast<std::size_t>(n_), -1);
  for (int s = 0; s < stages_; ++s) {
    enter(s);
    for (int e = l.front_rows[s]; e < l.front_rows[s + 1]; ++e) {
      const int r = l.rows_by_front[e];
      for (int g = l.row_start[r]; g < l.row_start[r + 1]; ++g)
        entry_position[l.row_entry[g]] = where_[jac_.cols[l.row_entry[g]]];
      std::sort(l.row_entry.begin() + l.row_start[r], l.row_entry.begin() + l.row_start[r + 1],
                [&](int a, int b) { return entry_position[a] < entry_position[b]; });
    }
    for (int e = l.front_hessian[s]; e < l.front_hessian[s + 1]; ++e) {
      const int k = l.hessian_by_front[e];
      l.hessian_positions[e] = {where_[hes_.rows[k]], where_[hes_.cols[k]]};
    }
    leave(s);
  }
  l.row_position.resize(l.row_entry.size());
  for (std::size_t e = 0; e < l.row_entry.size(); ++e) l.row_position[e] = entry_position[l.row_entry[e]];
}

// Where each position front s hands on lands in front s + 1.
void StageAnalysis::findHandedPositions() {
  for (int s = 0; s + 1 < stages_; ++s) {
    FrontVariables& f = layout_.fronts[s];
    enter(s + 1);
    f.next.resize(static_cast<std::size_t>(f.handed));
    for (int i = 0; i < f.handed; ++i) f.next[i] = where_[f.variables[f.pivots + i]];
    leave(s + 1);
  }
}

void StageAnalysis::enter(int s) {
  const std::vector<int>& variables = layout_.fronts[s].variables;
  for (std::size_t i = 0; i < variables.size(); ++i) where_[variables[i]] = static_cast<int>(i);
}

void StageAnalysis::leave(int s) {
  for (int j : layout_.fronts[s].variables) where_[j] = -1;
}

}  // namespace

FrontLayout analyseStages(const Problem& problem, const std::vector<char>& fixed) {
  return StageAnalysis(problem, fixed).take();
}

}  // namespace kleg
