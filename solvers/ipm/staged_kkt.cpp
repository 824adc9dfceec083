#include "kleg/solvers/ipm/staged_kkt.h"

#include <Eigen/Cholesky>
#include <algorithm>

#include "kleg/solvers/ipm/stage_analysis.h"

namespace kleg {
namespace {

/// Column-major offset of the lower-triangle entry (i, j) in the (p + r)²
/// matrix [K | S] of front f: in K, or K's size on in the r × r S.
int offsetInFront(const FrontVariables& f, int i, int j) {
  const int hi = std::max(i, j), lo = std::min(i, j), size = f.size();
  return lo < f.pivots ? hi + lo * size : size * f.pivots + (hi - f.pivots) + (lo - f.pivots) * f.handed;
}

}  // namespace

StagedKkt::StagedKkt(const Problem& problem, const std::vector<char>& fixed, FrontForm form)
    : layout_(analyseStages(problem, fixed)),
      jacobian_pattern_(problem.jacobianPattern()),
      hessian_pattern_(problem.hessianPattern()),
      stage_map_(problem.stages()),
      fixed_(fixed),
      constraint_count_(problem.constraintCount()),
      variable_count_(problem.variableCount()) {
  sizeCondensedFronts();
  placeCondensedValues();
  row_slot_.assign(static_cast<std::size_t>(constraint_count_), 0);
  if (form != FrontForm::kCondensed) analyseSplit(form);
}

// The condensed fronts' matrices and the scratch they share.
void StagedKkt::sizeCondensedFronts() {
  fronts_.resize(layout_.fronts.size());
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    const FrontVariables& f = layout_.fronts[s];
    fronts_[s].matrix.setZero(f.size(), f.pivots);
    fronts_[s].work.setZero(f.size());
  }
  const int widest_handed = layout_.widestHanded();
  for (auto& schur : schur_) schur.assign(static_cast<std::size_t>(widest_handed) * widest_handed, 0.0);
  row_values_.assign(static_cast<std::size_t>(layout_.widestRow()), 0.0);
}

// Where each Hessian entry and each entry of the handed Schur complement
// lands in the [K | S] of its front.
void StagedKkt::placeCondensedValues() {
  hessian_offset_.resize(layout_.hessian_by_front.size());
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    const FrontVariables& f = layout_.fronts[s];
    for (int e = layout_.front_hessian[s]; e < layout_.front_hessian[s + 1]; ++e)
      hessian_offset_[e] = offsetInFront(f, layout_.hessian_positions[e][0], layout_.hessian_positions[e][1]);
    if (s == 0) continue;
    // The lower triangle of the handed block of front s − 1, column by column.
    const FrontVariables& before = layout_.fronts[s - 1];
    const int br = before.handed;
    std::vector<int>& from_before = fronts_[s].from_before;
    from_before.clear();
    from_before.reserve(static_cast<std::size_t>(br) * (br + 1) / 2);
    for (int j = 0; j < br; ++j)
      for (int i = j; i < br; ++i) from_before.push_back(offsetInFront(f, before.next[i], before.next[j]));
  }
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

int StagedKkt::widestFront() const { return layout_.widestFront(); }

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
    const FrontVariables& f = layout_.fronts[s];
    Eigen::MatrixXd& K = fronts_[s].matrix;
    const int p = f.pivots, r = f.handed;
    const Eigen::Index k_size = K.size();
    Eigen::Map<Eigen::MatrixXd> S(schur_[current].data(), r, r);
    // The Cholesky factor and the solves read the lower triangle only.
    for (int j = 0; j < p; ++j) K.col(j).tail(p + r - j).setZero();
    S.triangularView<Eigen::Lower>().setZero();
    for (int e = layout_.front_hessian[s]; e < layout_.front_hessian[s + 1]; ++e) {
      const int k = layout_.hessian_by_front[e];
      const Eigen::Index offset = hessian_offset_[e];
      if (offset < k_size) K.data()[offset] += hessian[k];
      else S.data()[offset - k_size] += hessian[k];
    }
    for (int i = 0; i < p; ++i) K(i, i) += diagonal[f.variables[i]];
    for (int e = layout_.front_rows[s]; e < layout_.front_rows[s + 1]; ++e) {
      const int row = layout_.rows_by_front[e];
      const double w = row_weight[row];
      if (w == 0.0) continue;
      // Entries by rising position, one per column (the pattern is unique):
      // entry b after entry a lies below the diagonal in a's column.
      const int begin = layout_.row_start[row], count = layout_.rowEntries(row);
      const int* position = layout_.row_position.data() + begin;
      double* value = row_values_.data();
      for (int a = 0; a < count; ++a) value[a] = jacobian[layout_.row_entry[begin + a]];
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
      const int br = layout_.fronts[s - 1].handed;
      const double* handed = schur_[1 - current].data();
      const int* to = fronts_[s].from_before.data();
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
  const std::size_t count = fronts_.size();
  for (std::size_t s = 0; s < count; ++s) {
    const FrontVariables& f = layout_.fronts[s];
    Front& x = fronts_[s];
    const int p = f.pivots, r = f.handed;
    layout_.loadFront(static_cast<int>(s), b, s > 0 ? fronts_[s - 1].work.data() + layout_.fronts[s - 1].pivots : nullptr,
                      x.work);
    auto y = x.work.head(p);
    x.matrix.topRows(p).triangularView<Eigen::Lower>().solveInPlace(y);
    if (r == 0) continue;
    x.work.tail(r).noalias() -= x.matrix.bottomRows(r) * y;
  }
  for (std::size_t s = count; s-- > 0;) {
    const FrontVariables& f = layout_.fronts[s];
    Front& x = fronts_[s];
    const int p = f.pivots, r = f.handed;
    if (r > 0 && s + 1 < count) {
      for (int i = 0; i < r; ++i) x.work[p + i] = fronts_[s + 1].work[f.next[i]];
      x.work.head(p).noalias() -= x.matrix.bottomRows(r).transpose() * x.work.tail(r);
    }
    auto y = x.work.head(p);
    x.matrix.topRows(p).triangularView<Eigen::Lower>().transpose().solveInPlace(y);
  }
  layout_.unload(b, [&](int s, int i) { return fronts_[s].work[i]; });
}

}  // namespace kleg
