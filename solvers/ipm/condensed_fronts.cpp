#include "kleg/solvers/ipm/condensed_fronts.h"

#include <Eigen/Cholesky>
#include <algorithm>

namespace kleg {
namespace {

// Fronts up to this width are factored and solved by the loops of
// front_kernels.h; wider ones by Eigen's blocked kernels, which reach their
// rate there.
constexpr int kWidestLoopFront = 64;

/// Column-major offset of the lower-triangle entry (i, j) in the (p + r)²
/// matrix [K | S] of front f: in K, or K's size on in the r × r S.
int offsetInFront(const FrontVariables& f, int i, int j) {
  const int hi = std::max(i, j), lo = std::min(i, j), size = f.size();
  return lo < f.pivots ? hi + lo * size : size * f.pivots + (hi - f.pivots) + (lo - f.pivots) * f.handed;
}

}  // namespace

CondensedFronts::CondensedFronts(const FrontLayout& layout) : fronts_(layout.fronts.size()) {
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    const FrontVariables& f = layout.fronts[s];
    fronts_[s].matrix.setZero(f.size(), f.pivots);
    fronts_[s].work.setZero(f.size());
    if (f.size() <= kWidestLoopFront) fronts_[s].kernels = front_kernels::kernelsFor(f.pivots, f.handed);
    operations_ += frontCost(f.pivots, f.handed);
    solve_operations_ += frontSolveCost(f.pivots, f.handed);
  }
  const int widest_handed = layout.widestHanded();
  for (auto& schur : schur_) schur.assign(static_cast<std::size_t>(widest_handed) * widest_handed, 0.0);
  row_values_.assign(static_cast<std::size_t>(layout.widestRow()), 0.0);
  placeValues(layout);
  rows_.reserve(layout.rows_by_front.size());
  entry_.reserve(layout.row_entry.size());
  position_.reserve(layout.row_entry.size());
  for (const int row : layout.rows_by_front) {
    const int begin = layout.row_start[row], count = layout.rowEntries(row);
    rows_.push_back({row, static_cast<int>(entry_.size()), count});
    entry_.insert(entry_.end(), layout.row_entry.begin() + begin, layout.row_entry.begin() + begin + count);
    position_.insert(position_.end(), layout.row_position.begin() + begin, layout.row_position.begin() + begin + count);
  }
}

// Where each Hessian entry and each entry of the handed Schur complement
// lands in the [K | S] of its front.
void CondensedFronts::placeValues(const FrontLayout& layout) {
  hessian_to_.resize(layout.hessian_by_front.size());
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    const FrontVariables& f = layout.fronts[s];
    for (int e = layout.front_hessian[s]; e < layout.front_hessian[s + 1]; ++e)
      hessian_to_[e] = offsetInFront(f, layout.hessian_positions[e][0], layout.hessian_positions[e][1]);
    if (s == 0) continue;
    // The lower triangle of the handed block of front s − 1, column by column.
    const FrontVariables& before = layout.fronts[s - 1];
    const int br = before.handed;
    std::vector<int>& from_before = fronts_[s].from_before;
    from_before.reserve(static_cast<std::size_t>(br) * (br + 1) / 2);
    for (int j = 0; j < br; ++j)
      for (int i = j; i < br; ++i) from_before.push_back(offsetInFront(f, before.next[i], before.next[j]));
  }
}

bool CondensedFronts::factor(const FrontLayout& layout, const double* hessian, const double* jacobian,
                             const Eigen::VectorXd& diagonal, const Eigen::VectorXd& row_weight) {
  // Front by front, each assembled, handed the previous Schur complement and
  // factored while it is in cache.
  int current = 0;
  for (std::size_t s = 0; s < fronts_.size(); ++s) {
    const int r = layout.fronts[s].handed;
    Eigen::Map<Eigen::MatrixXd> S(schur_[current].data(), r, r);
    assemble(layout, static_cast<int>(s), S, schur_[1 - current].data(), hessian, jacobian, diagonal, row_weight);
    if (!eliminate(layout, static_cast<int>(s), S)) return false;
    current = 1 - current;
  }
  return true;
}

// Front s's values of H + diag(d) + Jᵀ diag(w) J and the Schur complement
// handed by front s − 1, lower triangles only, into K and S.
void CondensedFronts::assemble(const FrontLayout& layout, int s, Eigen::Map<Eigen::MatrixXd>& S, const double* handed,
                               const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                               const Eigen::VectorXd& row_weight) {
  const FrontVariables& f = layout.fronts[s];
  Eigen::MatrixXd& K = fronts_[s].matrix;
  const int p = f.pivots, r = f.handed;
  const Eigen::Index k_size = K.size();
  const auto add = [&](Eigen::Index offset, double value) {
    (offset < k_size ? K.data()[offset] : S.data()[offset - k_size]) += value;
  };
  // The Cholesky factor and the solves read the lower triangle only.
  // (Zeroed whole, each in one pass: the upper triangles are never read.)
  K.setZero();
  S.setZero();
  for (int e = layout.front_hessian[s]; e < layout.front_hessian[s + 1]; ++e)
    add(hessian_to_[e], hessian[layout.hessian_by_front[e]]);
  for (int i = 0; i < p; ++i) K(i, i) += diagonal[f.variables[i]];
  for (int e = layout.front_rows[s]; e < layout.front_rows[s + 1]; ++e) {
    const AssembledRow& assembled = rows_[e];
    const double w = row_weight[assembled.row];
    if (w == 0.0) continue;
    // Entries by rising position, one per column (the pattern is unique):
    // entry b after entry a lies below the diagonal in a's column.
    const int count = assembled.count;
    const int* position = position_.data() + assembled.begin;
    const int* entry = entry_.data() + assembled.begin;
    double* value = row_values_.data();
    for (int a = 0; a < count; ++a) value[a] = jacobian[entry[a]];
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
  if (s == 0) return;
  // The lower triangle handed on by front s − 1, column by column.
  const int br = layout.fronts[s - 1].handed;
  const int* to = fronts_[s].from_before.data();
  for (int j = 0; j < br; ++j)
    for (int i = j; i < br; ++i) add(*to++, handed[i + j * br]);
}

// K = [A; B] → [L; W] and S − W Wᵀ; false when A is not positive definite.
bool CondensedFronts::eliminate(const FrontLayout& layout, int s, Eigen::Map<Eigen::MatrixXd>& S) {
  const int p = layout.fronts[s].pivots, r = layout.fronts[s].handed;
  if (p == 0) return true;
  Eigen::MatrixXd& K = fronts_[s].matrix;
  if (fronts_[s].kernels.factor) return fronts_[s].kernels.factor(K.data(), S.data(), p, r);
  Eigen::Ref<Eigen::MatrixXd> A = K.topRows(p);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(A);
  if (llt.info() != Eigen::Success) return false;
  if (r > 0) {
    auto W = K.bottomRows(r);
    A.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(W);
    S.selfadjointView<Eigen::Lower>().rankUpdate(W, -1.0);
  }
  return true;
}

void CondensedFronts::solve(const FrontLayout& layout, Eigen::VectorXd& b) {
  const std::size_t count = fronts_.size();
  // Forward: L y = b front by front, each handing W y on.
  for (std::size_t s = 0; s < count; ++s) {
    const FrontVariables& f = layout.fronts[s];
    Front& x = fronts_[s];
    const int p = f.pivots, r = f.handed;
    layout.loadFront(static_cast<int>(s), b, s > 0 ? fronts_[s - 1].work.data() + layout.fronts[s - 1].pivots : nullptr,
                     x.work);
    if (x.kernels.forward) {
      x.kernels.forward(x.matrix.data(), x.work.data(), p, r);
      continue;
    }
    auto y = x.work.head(p);
    x.matrix.topRows(p).triangularView<Eigen::Lower>().solveInPlace(y);
    if (r == 0) continue;
    x.work.tail(r).noalias() -= x.matrix.bottomRows(r) * y;
  }
  // Backward: Lᵀ x = y − Wᵀ (what front s + 1 solved for the handed positions).
  for (std::size_t s = count; s-- > 0;) {
    const FrontVariables& f = layout.fronts[s];
    Front& x = fronts_[s];
    const int p = f.pivots, r = f.handed;
    const bool handed_back = r > 0 && s + 1 < count;
    if (handed_back)
      for (int i = 0; i < r; ++i) x.work[p + i] = fronts_[s + 1].work[f.next[i]];
    // The loops take the handed part from the work's tail: all of it, or none.
    if (x.kernels.backward && (handed_back || r == 0)) {
      x.kernels.backward(x.matrix.data(), x.work.data(), p, r);
      continue;
    }
    if (handed_back) x.work.head(p).noalias() -= x.matrix.bottomRows(r).transpose() * x.work.tail(r);
    auto y = x.work.head(p);
    x.matrix.topRows(p).triangularView<Eigen::Lower>().transpose().solveInPlace(y);
  }
  layout.unload(b, [&](int s, int i) { return fronts_[s].work[i]; });
}

}  // namespace kleg
