#include "kleg/solvers/ipm/staged_kkt.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <climits>

namespace kleg {
namespace {

constexpr int kCoupling = -1;
constexpr int kFixed = -2;

}  // namespace

StagedKkt::StagedKkt(const Problem& problem, const std::vector<char>& fixed, FrontForm form)
    : jacobian_pattern_(problem.jacobianPattern()),
      hessian_pattern_(problem.hessianPattern()),
      stage_map_(problem.stages()),
      fixed_(fixed),
      constraint_count_(problem.constraintCount()),
      variable_count_(problem.variableCount()) {
  const int n = variable_count_;
  const int m = problem.constraintCount();
  const StageMap& map = problem.stages();
  const int stages = map.stage_count;
  const SparsityPattern& jac = problem.jacobianPattern();
  const SparsityPattern& hes = problem.hessianPattern();

  std::vector<int> stage(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const StageSpan& span = map.spans[static_cast<std::size_t>(j)];
    stage[j] = fixed[j] ? kFixed : span.coupling() ? kCoupling : span.first;
  }

  // Jacobian entries grouped by row, fixed columns left out.
  row_start_.assign(static_cast<std::size_t>(m) + 1, 0);
  for (int k = 0; k < jac.nonZeros(); ++k)
    if (stage[jac.cols[k]] != kFixed) ++row_start_[jac.rows[k] + 1];
  for (int r = 0; r < m; ++r) row_start_[r + 1] += row_start_[r];
  row_entry_.assign(static_cast<std::size_t>(row_start_[m]), 0);
  {
    std::vector<int> fill(row_start_.begin(), row_start_.end() - 1);
    for (int k = 0; k < jac.nonZeros(); ++k)
      if (stage[jac.cols[k]] != kFixed) row_entry_[fill[jac.rows[k]]++] = k;
  }
  const auto rowColumns = [&](int r, auto&& visit) {
    for (int e = row_start_[r]; e < row_start_[r + 1]; ++e) visit(jac.cols[row_entry_[e]]);
  };

  // A row or Hessian entry must join neighbouring stages at most: the
  // variables of earlier stages it touches become coupling variables.
  for (int r = 0; r < m; ++r) {
    int hi = -1;
    rowColumns(r, [&](int j) { hi = std::max(hi, stage[j]); });
    rowColumns(r, [&](int j) {
      if (stage[j] >= 0 && stage[j] < hi - 1) stage[j] = kCoupling;
    });
  }
  for (int k = 0; k < hes.nonZeros(); ++k) {
    int& a = stage[hes.rows[k]];
    int& b = stage[hes.cols[k]];
    if (a >= 0 && b >= 0 && std::abs(a - b) > 1) (a < b ? a : b) = kCoupling;
  }

  // The range of fronts each coupling variable lives in, and the front each
  // row and Hessian entry is assembled in: the first stage it touches, or,
  // touching coupling variables only, the latest first front of theirs.
  std::vector<int> lo(static_cast<std::size_t>(n), INT_MAX), hi(static_cast<std::size_t>(n), -1);
  const auto live = [&](int j, int front) {
    lo[j] = std::min(lo[j], front);
    hi[j] = std::max(hi[j], front);
  };
  row_front_.assign(static_cast<std::size_t>(m), -1);
  hessian_front_.assign(static_cast<std::size_t>(hes.nonZeros()), -1);
  for (int r = 0; r < m; ++r) {
    int first = INT_MAX;
    rowColumns(r, [&](int j) {
      if (stage[j] >= 0) first = std::min(first, stage[j]);
    });
    if (first == INT_MAX) continue;
    row_front_[r] = first;
    rowColumns(r, [&](int j) {
      if (stage[j] == kCoupling) live(j, first);
    });
  }
  for (int k = 0; k < hes.nonZeros(); ++k) {
    const int a = hes.rows[k], b = hes.cols[k];
    if (stage[a] == kFixed || stage[b] == kFixed) continue;
    if (stage[a] >= 0 || stage[b] >= 0) {
      const int first = std::min(stage[a] >= 0 ? stage[a] : INT_MAX, stage[b] >= 0 ? stage[b] : INT_MAX);
      hessian_front_[k] = first;
      if (stage[a] == kCoupling) live(a, first);
      if (stage[b] == kCoupling) live(b, first);
    }
  }
  const auto commonFront = [&](auto&& each) {
    int front = 0;
    each([&](int j) {
      if (hi[j] >= 0) front = std::max(front, lo[j]);
    });
    each([&](int j) { live(j, front); });
    return front;
  };
  for (int r = 0; r < m; ++r) {
    if (row_front_[r] >= 0 || row_start_[r] == row_start_[r + 1]) continue;
    row_front_[r] = commonFront([&](auto&& visit) { rowColumns(r, visit); });
  }
  for (int k = 0; k < hes.nonZeros(); ++k) {
    const int a = hes.rows[k], b = hes.cols[k];
    if (hessian_front_[k] >= 0 || stage[a] == kFixed || stage[b] == kFixed) continue;
    hessian_front_[k] = commonFront([&](auto&& visit) {
      visit(a);
      visit(b);
    });
  }
  for (int j = 0; j < n; ++j)
    if (stage[j] == kCoupling) {
      ++coupling_count_;
      if (hi[j] < 0) lo[j] = hi[j] = 0;
    }

  // The fronts: [stage s, couplings ending at s | stage s + 1, couplings going on].
  std::vector<std::vector<int>> in_stage(static_cast<std::size_t>(stages)), ending(static_cast<std::size_t>(stages)),
      going_on(static_cast<std::size_t>(stages));
  for (int j = 0; j < n; ++j) {
    if (stage[j] >= 0) in_stage[stage[j]].push_back(j);
    if (stage[j] != kCoupling) continue;
    ending[hi[j]].push_back(j);
    for (int s = lo[j]; s < hi[j]; ++s) going_on[s].push_back(j);
  }
  // The variables of stage s + 1 that front s hands on are those its rows
  // and Hessian entries touch; the others meet stage s nowhere.
  std::vector<int> touched_by(static_cast<std::size_t>(n), -1);
  const auto touch = [&](int j, int front) {
    if (stage[j] == front + 1) touched_by[j] = front;
  };
  for (int r = 0; r < m; ++r)
    if (row_front_[r] >= 0) rowColumns(r, [&](int j) { touch(j, row_front_[r]); });
  for (int k = 0; k < hes.nonZeros(); ++k)
    if (hessian_front_[k] >= 0) {
      touch(hes.rows[k], hessian_front_[k]);
      touch(hes.cols[k], hessian_front_[k]);
    }
  fronts_.resize(static_cast<std::size_t>(stages));
  pivot_front_.assign(static_cast<std::size_t>(n), -1);
  pivot_position_.assign(static_cast<std::size_t>(n), -1);
  for (int s = 0; s < stages; ++s) {
    Front& f = fronts_[s];
    f.variables = in_stage[s];
    f.variables.insert(f.variables.end(), ending[s].begin(), ending[s].end());
    f.pivots = static_cast<int>(f.variables.size());
    if (s + 1 < stages)
      for (int j : in_stage[s + 1])
        if (touched_by[j] == s) f.variables.push_back(j);
    f.variables.insert(f.variables.end(), going_on[s].begin(), going_on[s].end());
    f.handed = static_cast<int>(f.variables.size()) - f.pivots;
    const int size = f.pivots + f.handed;
    f.matrix.setZero(size, f.pivots);
    f.work.setZero(size);
    for (int i = 0; i < f.pivots; ++i) {
      pivot_front_[f.variables[i]] = s;
      pivot_position_[f.variables[i]] = i;
    }
  }

  int widest_handed = 0;
  for (const Front& f : fronts_) widest_handed = std::max(widest_handed, f.handed);
  for (auto& schur : schur_) schur.assign(static_cast<std::size_t>(widest_handed) * widest_handed, 0.0);

  // Positions, with a scratch map of the current front.
  std::vector<int> where(static_cast<std::size_t>(n), -1);
  const auto enter = [&](int s) {
    for (std::size_t i = 0; i < fronts_[s].variables.size(); ++i) where[fronts_[s].variables[i]] = static_cast<int>(i);
  };
  const auto leave = [&](int s) {
    for (int j : fronts_[s].variables) where[j] = -1;
  };
  std::vector<std::vector<int>> rows_at(static_cast<std::size_t>(stages)), hessian_at(static_cast<std::size_t>(stages));
  for (int r = 0; r < m; ++r)
    if (row_front_[r] >= 0) rows_at[row_front_[r]].push_back(r);
  for (int k = 0; k < hes.nonZeros(); ++k)
    if (hessian_front_[k] >= 0) hessian_at[hessian_front_[k]].push_back(k);
  front_rows_.assign(1, 0);
  front_hessian_.assign(1, 0);
  for (int s = 0; s < stages; ++s) {
    rows_by_front_.insert(rows_by_front_.end(), rows_at[s].begin(), rows_at[s].end());
    hessian_by_front_.insert(hessian_by_front_.end(), hessian_at[s].begin(), hessian_at[s].end());
    front_rows_.push_back(static_cast<int>(rows_by_front_.size()));
    front_hessian_.push_back(static_cast<int>(hessian_by_front_.size()));
  }
  entry_position_.assign(static_cast<std::size_t>(jac.nonZeros()), -1);
  hessian_offset_.assign(static_cast<std::size_t>(hes.nonZeros()), -1);
  std::vector<int> hessian_a(static_cast<std::size_t>(hes.nonZeros()), -1), hessian_b = hessian_a;
  for (int s = 0; s < stages; ++s) {
    Front& f = fronts_[s];
    const int size = f.pivots + f.handed;
    enter(s);
    for (int r : rows_at[s]) {
      for (int e = row_start_[r]; e < row_start_[r + 1]; ++e) entry_position_[row_entry_[e]] = where[jac.cols[row_entry_[e]]];
      // By rising position, so that each pair lands below the diagonal as it comes.
      std::sort(row_entry_.begin() + row_start_[r], row_entry_.begin() + row_start_[r + 1],
                [&](int a, int b) { return entry_position_[a] < entry_position_[b]; });
    }
    for (int k : hessian_at[s]) {
      const int a = where[hes.rows[k]], b = where[hes.cols[k]];
      hessian_a[k] = a, hessian_b[k] = b;
      const int hi = std::max(a, b), lo = std::min(a, b);
      hessian_offset_[k] = lo < f.pivots ? hi + lo * size : size * f.pivots + (hi - f.pivots) + (lo - f.pivots) * f.handed;
    }
    leave(s);
    if (s > 0) {
      // The lower triangle of the handed block of front s − 1, column by column.
      const Front& before = fronts_[s - 1];
      const int br = before.handed;
      f.from_before.clear();
      f.from_before.reserve(static_cast<std::size_t>(br) * (br + 1) / 2);
      for (int j = 0; j < br; ++j)
        for (int i = j; i < br; ++i) {
          const int a = std::max(before.next[i], before.next[j]), b = std::min(before.next[i], before.next[j]);
          f.from_before.push_back(b < f.pivots ? a + b * size : size * f.pivots + (a - f.pivots) + (b - f.pivots) * f.handed);
        }
    }
    if (s + 1 < stages) {
      enter(s + 1);
      f.next.resize(static_cast<std::size_t>(f.handed));
      for (int i = 0; i < f.handed; ++i) f.next[i] = where[f.variables[f.pivots + i]];
      leave(s + 1);
    }
  }
  row_position_.resize(row_entry_.size());
  for (std::size_t e = 0; e < row_entry_.size(); ++e) row_position_[e] = entry_position_[row_entry_[e]];
  int widest_row = 0;
  for (int r = 0; r < m; ++r) widest_row = std::max(widest_row, row_start_[r + 1] - row_start_[r]);
  row_values_.assign(static_cast<std::size_t>(widest_row), 0.0);
  row_slot_.assign(static_cast<std::size_t>(m), 0);
  if (form != FrontForm::kCondensed) analyseSplit(form, hessian_a, hessian_b);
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
  return true;
}

int StagedKkt::widestFront() const {
  int widest = 0;
  for (const Front& f : fronts_) widest = std::max(widest, f.pivots + f.handed);
  return widest;
}

bool StagedKkt::factor(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                       const Eigen::VectorXd& row_weight) {
  // The split fronts need their blocks of pivots positive definite on their
  // own; where one is not, the condensed fronts decide M's inertia.
  split_factored_ = !splits_.empty() && factorSplit(hessian, jacobian, diagonal, row_weight);
  return split_factored_ || factorCondensed(hessian, jacobian, diagonal, row_weight);
}

void StagedKkt::solve(Eigen::VectorXd& b) {
  if (split_factored_) solveSplit(b, nullptr, nullptr);
  else solveCondensed(b);
}

void StagedKkt::solve(Eigen::VectorXd& b, const Eigen::VectorXd& c, Eigen::VectorXd& y) {
  if (split_factored_) solveSplit(b, &c, &y);
  else solveCondensed(b);
}

bool StagedKkt::factorCondensed(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                                const Eigen::VectorXd& row_weight) {
  // Front by front, each assembled, handed the previous Schur complement and
  // factored while it is in cache.
  int current = 0;
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    Front& f = fronts_[s];
    Eigen::MatrixXd& K = f.matrix;
    const int p = f.pivots, r = f.handed;
    const Eigen::Index k_size = K.size();
    Eigen::Map<Eigen::MatrixXd> S(schur_[current].data(), r, r);
    // The Cholesky factor and the solves read the lower triangle only.
    for (int j = 0; j < p; ++j) K.col(j).tail(p + r - j).setZero();
    S.triangularView<Eigen::Lower>().setZero();
    for (int e = front_hessian_[s]; e < front_hessian_[s + 1]; ++e) {
      const int k = hessian_by_front_[e];
      const Eigen::Index offset = hessian_offset_[k];
      if (offset < k_size) K.data()[offset] += hessian[k];
      else S.data()[offset - k_size] += hessian[k];
    }
    for (int i = 0; i < p; ++i) K(i, i) += diagonal[f.variables[i]];
    for (int e = front_rows_[s]; e < front_rows_[s + 1]; ++e) {
      const int row = rows_by_front_[e];
      const double w = row_weight[row];
      if (w == 0.0) continue;
      // Entries by rising position, one per column (the pattern is unique):
      // entry b after entry a lies below the diagonal in a's column.
      const int begin = row_start_[row], count = row_start_[row + 1] - begin;
      const int* position = row_position_.data() + begin;
      double* value = row_values_.data();
      for (int a = 0; a < count; ++a) value[a] = jacobian[row_entry_[begin + a]];
      for (int a = 0; a < count; ++a) {
        const int pa = position[a];
        const double va = w * value[a];
        // Column pa of K, or column pa − p of S with its rows shifted by p.
        const bool in_k = pa < p;
        double* column = in_k ? K.data() + static_cast<Eigen::Index>(pa) * K.rows()
                              : S.data() + static_cast<Eigen::Index>(pa - p) * r;
        const int shift = in_k ? 0 : p;
        column[pa - shift] += va * value[a];
        for (int b = a + 1; b < count; ++b) column[position[b] - shift] += va * value[b];
      }
    }
    if (s > 0) {
      // The lower triangle handed on by front s − 1, column by column.
      const Front& before = fronts_[s - 1];
      const int br = before.handed;
      const double* handed = schur_[1 - current].data();
      const int* to = f.from_before.data();
      for (int j = 0; j < br; ++j)
        for (int i = j; i < br; ++i, ++to) {
          const Eigen::Index offset = *to;
          (offset < k_size ? K.data()[offset] : S.data()[offset - k_size]) += handed[i + j * br];
        }
    }
    if (p > 0) {
      Eigen::Ref<Eigen::MatrixXd> A = K.topRows(p);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(A);
      if (llt.info() != Eigen::Success) return false;
      if (r > 0) {
        auto W = K.bottomRows(r);
        A.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(W);
        S.selfadjointView<Eigen::Lower>().rankUpdate(W, -1.0);
      }
    }
    current = 1 - current;
  }
  return true;
}

void StagedKkt::solveCondensed(Eigen::VectorXd& b) {
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    Front& f = fronts_[s];
    const int p = f.pivots, r = f.handed;
    for (int i = 0; i < p; ++i) f.work[i] = b[f.variables[i]];
    f.work.tail(r).setZero();
    if (s > 0) {
      const Front& before = fronts_[s - 1];
      for (int i = 0; i < before.handed; ++i) f.work[before.next[i]] += before.work[before.pivots + i];
    }
    auto y = f.work.head(p);
    f.matrix.topRows(p).triangularView<Eigen::Lower>().solveInPlace(y);
    if (r == 0) continue;
    f.work.tail(r).noalias() -= f.matrix.bottomRows(r) * y;
  }
  for (std::size_t s = fronts_.size(); s-- > 0;) {
    Front& f = fronts_[s];
    const int p = f.pivots, r = f.handed;
    if (r > 0 && s + 1 < fronts_.size()) {
      for (int i = 0; i < r; ++i) f.work[p + i] = fronts_[s + 1].work[f.next[i]];
      f.work.head(p).noalias() -= f.matrix.bottomRows(r).transpose() * f.work.tail(r);
    }
    auto x = f.work.head(p);
    f.matrix.topRows(p).triangularView<Eigen::Lower>().transpose().solveInPlace(x);
  }
  for (int j = 0; j < variable_count_; ++j)
    b[j] = pivot_front_[j] >= 0 ? fronts_[pivot_front_[j]].work[pivot_position_[j]] : 0.0;
}

}  // namespace kleg
