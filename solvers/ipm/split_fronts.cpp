#include "kleg/solvers/ipm/split_fronts.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace kleg {
namespace {

constexpr int kKeptRowEntries = 8;  // a row with this many entries is kept as a slot
constexpr int kLargestBlock = 6;    // groups of at most this many pivots are blocks

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Factors the (c + nb) × c block [L; W] (column-major, leading dimension
// c + nb) in place and subtracts W Wᵀ, pair by pair in update_to's order,
// through add(to, value). With the size C known (the three forces of a
// leg) the loops unroll; C = 0 takes c at run time. False when a pivot is
// not positive.
template <int C, typename Add>
bool factorBlock(double* B, int c_dynamic, int nb, const int* update, Add&& add) {
  const int c = C > 0 ? C : c_dynamic, ld = c + nb;
  for (int k = 0; k < c; ++k) {
    double* column = B + k * ld;
    for (int m = 0; m < k; ++m) {
      const double* before = B + m * ld;
      const double l = before[k];
      for (int i = k; i < ld; ++i) column[i] -= l * before[i];
    }
    if (!(column[k] > 0.0)) return false;
    const double pivot = std::sqrt(column[k]);
    column[k] = pivot;
    for (int i = k + 1; i < ld; ++i) column[i] /= pivot;
  }
  const double* W = B + c;
  for (int j = 0; j < nb; ++j)
    for (int i = j; i < nb; ++i) {
      double sum = 0.0;
      for (int k = 0; k < c; ++k) sum += W[i + k * ld] * W[j + k * ld];
      add(*update++, -sum);
    }
  return true;
}

}  // namespace

/// A destination: 2 × offset in the front's storage, 2 × offset + 1 in the
/// Schur complement it hands on.
struct SplitFronts::Sink {
  double* base[2];
  void operator()(int to, double value) const { base[to & 1][to >> 1] += value; }
};

/// The analysis of front s's split, its steps run in the order declared.
/// The nodes it joins are the front's positions 0 … p + r − 1 and, from
/// slot_node_ on, its slots.
class SplitFronts::FrontAnalysis {
 public:
  FrontAnalysis(const FrontLayout& layout, int s, Split& x, double& operations, double& solve_operations)
      : l_(layout), s_(s), x_(x), operations_(operations), solve_operations_(solve_operations), f_(layout.fronts[s]),
        p_(f_.pivots), r_(f_.handed),
        slot_node_(f_.size()) {
    keepRows();
    groupPivots();
    formBlocks();
    findNeighbours();
    placeValues();
    sizeWorkspaces();
  }

 private:
  void keepRows();
  void groupPivots();
  void formBlocks();
  void findNeighbours();
  void placeValues();
  void sizeWorkspaces();

  /// visit(u, v) for the positions of each Hessian entry of the front.
  template <typename Visit>
  void forEachHessianPair(Visit&& visit) const {
    for (int e = l_.front_hessian[s_]; e < l_.front_hessian[s_ + 1]; ++e)
      visit(l_.hessian_positions[e][0], l_.hessian_positions[e][1]);
  }
  /// visit(u, v) for each pair of entries e < g (e ≤ g with the diagonal) of a condensed row.
  template <typename Visit>
  void forEachRowPair(bool diagonal, Visit&& visit) const {
    for (int row : x_.condensed_rows)
      for (int e = l_.row_start[row]; e < l_.row_start[row + 1]; ++e)
        for (int g = diagonal ? e : e + 1; g < l_.row_start[row + 1]; ++g) visit(l_.row_position[e], l_.row_position[g]);
  }
  /// visit(k, u) for each entry of slot k's row, u its position.
  template <typename Visit>
  void forEachSlotEntry(Visit&& visit) const {
    for (int k = 0; k < a_; ++k) {
      const int row = x_.slot_rows[k];
      for (int e = l_.row_start[row]; e < l_.row_start[row + 1]; ++e) visit(k, l_.row_position[e]);
    }
  }
  /// visit(u, v) for each pair j < i (j ≤ i with the diagonal) front s − 1 hands on, column by column.
  template <typename Visit>
  void forEachHandedPair(bool diagonal, Visit&& visit) const {
    if (s_ == 0) return;
    const FrontVariables& before = l_.fronts[s_ - 1];
    for (int j = 0; j < before.handed; ++j)
      for (int i = diagonal ? j : j + 1; i < before.handed; ++i) visit(before.next[i], before.next[j]);
  }
  int denseIndex(int node) const { return node >= slot_node_ ? node - slot_node_ : x_.position_index[node]; }
  int blockOf(int node) const { return node >= slot_node_ ? -1 : x_.position_block[node]; }
  int denseTo(int du, int dv) const;
  int pairTo(int u, int v) const;

  const FrontLayout& l_;
  const int s_;
  Split& x_;
  double& operations_;
  double& solve_operations_;
  const FrontVariables& f_;
  const int p_, r_, slot_node_;
  int a_ = 0, q_ = 0, dense_ = 0;  // slots, rest, dense indices: a + q + r
  int block_values_ = 0;
  std::vector<char> handed_in_;                  // per pivot: joined by the Schur complement handed in
  std::vector<int> parent_, group_size_;         // the groups of pivots, as a union-find forest
  std::vector<std::vector<int>> neighbour_of_;  // per block and dense index: its row in the block's W; −1: none
};

// The rows with many entries are kept as slots, the others condensed.
void SplitFronts::FrontAnalysis::keepRows() {
  for (int e = l_.front_rows[s_]; e < l_.front_rows[s_ + 1]; ++e) {
    const int row = l_.rows_by_front[e];
    (l_.rowEntries(row) >= kKeptRowEntries ? x_.slot_rows : x_.condensed_rows).push_back(row);
  }
  a_ = x_.slots = static_cast<int>(x_.slot_rows.size());
}

// The pivots the Schur complement handed in joins (the stage's states)
// stay dense; the others fall into groups joined by Hessian entries and
// condensed rows.
void SplitFronts::FrontAnalysis::groupPivots() {
  handed_in_.assign(static_cast<std::size_t>(p_), 0);
  if (s_ > 0)
    for (int i : l_.fronts[s_ - 1].next)
      if (i < p_) handed_in_[i] = 1;
  parent_.resize(static_cast<std::size_t>(p_));
  std::iota(parent_.begin(), parent_.end(), 0);
  const auto join = [&](int i, int j) {
    if (i < p_ && j < p_ && !handed_in_[i] && !handed_in_[j]) parent_[findRoot(parent_, i)] = findRoot(parent_, j);
  };
  forEachHessianPair(join);
  forEachRowPair(false, join);
  group_size_.assign(static_cast<std::size_t>(p_), 0);
  for (int i = 0; i < p_; ++i) ++group_size_[findRoot(parent_, i)];
}

// The small groups become blocks; dense indices: slots, the pivots in no
// block, the handed positions.
void SplitFronts::FrontAnalysis::formBlocks() {
  const int size = f_.size();
  x_.position_block.assign(static_cast<std::size_t>(size), -1);
  x_.position_index.assign(static_cast<std::size_t>(size), -1);
  std::vector<int> block_of_root(static_cast<std::size_t>(p_), -1);
  for (int i = 0; i < p_; ++i) {
    const int root = findRoot(parent_, i);
    if (handed_in_[i] || group_size_[root] > kLargestBlock) continue;
    if (block_of_root[root] < 0) {
      block_of_root[root] = static_cast<int>(x_.blocks.size());
      x_.blocks.emplace_back();
    }
    Block& block = x_.blocks[block_of_root[root]];
    x_.position_block[i] = block_of_root[root];
    x_.position_index[i] = block.size++;
  }
  for (int i = 0; i < p_; ++i)
    if (x_.position_block[i] < 0) x_.position_index[i] = a_ + x_.rest++;
  q_ = x_.rest;
  dense_ = a_ + q_ + r_;
  for (int i = p_; i < size; ++i) x_.position_index[i] = a_ + q_ + (i - p_);
  for (Block& block : x_.blocks) block.work = block_values_, block_values_ += block.size;
}

// Each block's neighbours, the dense indices it meets, and the storage of
// the blocks and the dense matrix.
void SplitFronts::FrontAnalysis::findNeighbours() {
  neighbour_of_.assign(x_.blocks.size(), std::vector<int>(static_cast<std::size_t>(dense_), -1));
  const auto meet = [&](int u, int v) {
    const int bu = blockOf(u), bv = blockOf(v);
    if (bu >= 0 && bv != bu) neighbour_of_[bu][denseIndex(v)] = 0;
    if (bv >= 0 && bu != bv) neighbour_of_[bv][denseIndex(u)] = 0;
  };
  forEachHessianPair(meet);
  forEachRowPair(false, meet);
  forEachSlotEntry([&](int k, int u) { meet(slot_node_ + k, u); });
  forEachHandedPair(false, meet);
  int offset = 0;
  for (std::size_t b = 0; b < x_.blocks.size(); ++b) {
    Block& block = x_.blocks[b];
    for (int d = 0; d < dense_; ++d)
      if (neighbour_of_[b][d] == 0) {
        neighbour_of_[b][d] = block.size + static_cast<int>(block.neighbours.size());
        block.neighbours.push_back(d);
      }
    const int nb = static_cast<int>(block.neighbours.size());
    block.offset = offset;
    offset += (block.size + nb) * block.size;
    operations_ += frontCost(block.size, nb);
    solve_operations_ += frontSolveCost(block.size, nb);
  }
  x_.dense_offset = offset;
  x_.storage.assign(static_cast<std::size_t>(offset + dense_ * (a_ + q_)), 0.0);
  operations_ += frontCost(a_ + q_, r_);
  solve_operations_ += frontSolveCost(a_ + q_, r_);
}

// Where the value joining dense indices du and dv lands.
inline int SplitFronts::FrontAnalysis::denseTo(int du, int dv) const {
  const int hi = std::max(du, dv), lo = std::min(du, dv), aq = a_ + q_;
  return lo < aq ? (x_.dense_offset + hi + lo * dense_) << 1 : (((hi - aq) + (lo - aq) * r_) << 1) | 1;
}

// Where the value joining nodes u and v lands: in a block's [L; W] when
// either is in one, else in the dense matrix or the Schur complement.
inline int SplitFronts::FrontAnalysis::pairTo(int u, int v) const {
  const int bu = blockOf(u), bv = blockOf(v);
  if (bu < 0 && bv < 0) return denseTo(denseIndex(u), denseIndex(v));
  if (bu < 0) std::swap(u, v);
  const int b = std::max(bu, bv);
  const Block& block = x_.blocks[b];
  const int rows = block.size + static_cast<int>(block.neighbours.size());
  const int lu = x_.position_index[u];
  const int lv = blockOf(v) == b ? x_.position_index[v] : neighbour_of_[b][denseIndex(v)];
  return (lv >= block.size ? block.offset + lv + lu * rows : block.offset + std::max(lu, lv) + std::min(lu, lv) * rows)
         << 1;
}

// The destination of every value factor() assembles.
void SplitFronts::FrontAnalysis::placeValues() {
  forEachHessianPair([&](int u, int v) { x_.hessian_to.push_back(pairTo(u, v)); });
  for (int i = 0; i < p_; ++i) x_.diagonal_to.push_back(pairTo(i, i));
  forEachRowPair(true, [&](int u, int v) { x_.pair_to.push_back(pairTo(u, v)); });
  for (int k = 0; k < a_; ++k) x_.slot_to.push_back(pairTo(slot_node_ + k, slot_node_ + k));
  forEachSlotEntry([&](int k, int u) { x_.entry_to.push_back(pairTo(slot_node_ + k, u)); });
  forEachHandedPair(true, [&](int u, int v) { x_.from_before.push_back(pairTo(u, v)); });
  for (Block& block : x_.blocks) {
    const int nb = static_cast<int>(block.neighbours.size());
    for (int j = 0; j < nb; ++j)
      for (int i = j; i < nb; ++i) block.update_to.push_back(denseTo(block.neighbours[i], block.neighbours[j]));
  }
}

// The scratch of the solves and of the Schur update.
void SplitFronts::FrontAnalysis::sizeWorkspaces() {
  x_.dense_work.setZero(dense_);
  x_.handed_rows.assign(static_cast<std::size_t>(r_ * (a_ + q_)), 0.0);
  x_.block_work.setZero(block_values_);
  x_.by_position.setZero(f_.size());
}

SplitFronts::SplitFronts(const FrontLayout& layout, double budget) : splits_(layout.fronts.size()) {
  for (std::size_t s = 0; s < splits_.size(); ++s) FrontAnalysis(layout, static_cast<int>(s), splits_[s], operations_, solve_operations_);
  if (!(operations_ < budget)) {
    splits_ = {};
    return;
  }
  shareIndexArrays();
  row_slot_.assign(layout.row_start.size() - 1, 0);
  for (const Split& x : splits_)
    for (int row : x.slot_rows) row_slot_[row] = 1;
  const int widest_handed = layout.widestHanded();
  for (auto& schur : schur_) schur.assign(static_cast<std::size_t>(widest_handed) * widest_handed, 0.0);
}

bool SplitFronts::Split::sharesIndexArraysWith(const Split& o) const {
  return slots == o.slots && rest == o.rest && dense_offset == o.dense_offset && hessian_to == o.hessian_to &&
         diagonal_to == o.diagonal_to && pair_to == o.pair_to && entry_to == o.entry_to && slot_to == o.slot_to &&
         from_before == o.from_before && position_block == o.position_block && position_index == o.position_index &&
         blocks == o.blocks;
}

// Fronts of the same shape (a contact run's stages) would each hold the
// same index arrays; one copy of each keeps the factorization's reads in
// cache.
void SplitFronts::shareIndexArrays() {
  std::vector<int> owners;
  for (int s = 0; s < static_cast<int>(splits_.size()); ++s) {
    Split& x = splits_[s];
    x.pattern = s;
    for (int o : owners)
      if (splits_[o].sharesIndexArraysWith(x)) {
        x.pattern = o;
        break;
      }
    if (x.pattern == s) {
      owners.push_back(s);
      continue;
    }
    x.hessian_to = x.diagonal_to = x.pair_to = x.entry_to = x.slot_to = x.from_before = {};
    x.position_block = x.position_index = {};
    x.blocks = {};
  }
}

bool SplitFronts::factor(const FrontLayout& layout, const double* hessian, const double* jacobian,
                         const Eigen::VectorXd& diagonal, const Eigen::VectorXd& row_weight) {
  int current = 0;
  for (std::size_t s = 0; s < splits_.size(); ++s) {
    const int r = layout.fronts[s].handed;
    Split& x = splits_[s];
    Eigen::Map<Eigen::MatrixXd> S(schur_[current].data(), r, r);
    std::fill(x.storage.begin(), x.storage.end(), 0.0);
    S.triangularView<Eigen::Lower>().setZero();
    const Sink add{{x.storage.data(), S.data()}};
    assemble(layout, static_cast<int>(s), add, schur_[1 - current].data(), hessian, jacobian, diagonal, row_weight);
    if (!eliminateBlocks(static_cast<int>(s), add) || !eliminateDense(layout, static_cast<int>(s), S)) return false;
    current = 1 - current;
  }
  return true;
}

// Front s's values of H + diag(d) + J_cᵀ w_c J_c, the kept rows [J_s, −1/w_s]
// and the Schur complement handed by front s − 1, each at its destination.
void SplitFronts::assemble(const FrontLayout& layout, int s, const Sink& add, const double* handed,
                           const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                           const Eigen::VectorXd& row_weight) const {
  const FrontVariables& f = layout.fronts[s];
  const Split& x = splits_[s];
  const Split& m = splits_[x.pattern];  // its index arrays
  const int first_hessian = layout.front_hessian[s];
  for (int e = first_hessian; e < layout.front_hessian[s + 1]; ++e)
    add(m.hessian_to[e - first_hessian], hessian[layout.hessian_by_front[e]]);
  for (int i = 0; i < f.pivots; ++i) add(m.diagonal_to[i], diagonal[f.variables[i]]);
  const int* to = m.pair_to.data();
  for (int row : x.condensed_rows) {
    const int begin = layout.row_start[row], count = layout.rowEntries(row);
    const double w = row_weight[row];
    if (w == 0.0) {
      to += count * (count + 1) / 2;
      continue;
    }
    for (int e = 0; e < count; ++e) {
      const double we = w * jacobian[layout.row_entry[begin + e]];
      for (int g = e; g < count; ++g) add(*to++, we * jacobian[layout.row_entry[begin + g]]);
    }
  }
  to = m.entry_to.data();
  for (int k = 0; k < x.slots; ++k) {
    const int row = x.slot_rows[k];
    const int begin = layout.row_start[row], count = layout.rowEntries(row);
    const double w = row_weight[row];
    add(m.slot_to[k], w == 0.0 ? -1.0 : -1.0 / w);  // a row left out: a slot of its own
    if (w != 0.0)
      for (int e = 0; e < count; ++e) add(to[e], jacobian[layout.row_entry[begin + e]]);
    to += count;
  }
  if (s == 0) return;
  const int br = layout.fronts[s - 1].handed;
  to = m.from_before.data();
  for (int j = 0; j < br; ++j)
    for (int i = j; i < br; ++i) add(*to++, handed[i + j * br]);
}

// The blocks of front s, each factored and its update added where it lands.
bool SplitFronts::eliminateBlocks(int s, const Sink& add) {
  Split& x = splits_[s];
  const Split& m = splits_[x.pattern];
  // The blocks are a few pivots each: plain loops beat a general kernel.
  for (const Block& block : m.blocks) {
    const int c = block.size, nb = static_cast<int>(block.neighbours.size());
    double* B = x.storage.data() + block.offset;
    const int* update = block.update_to.data();
    const bool positive = c == 3   ? factorBlock<3>(B, c, nb, update, add)
                          : c == 1 ? factorBlock<1>(B, c, nb, update, add)
                                   : factorBlock<0>(B, c, nb, update, add);
    if (!positive) return false;
  }
  return true;
}

// The dense matrix of front s: the slots (negative pivots), then the rest
// of the pivots, then their update of the Schur complement S.
bool SplitFronts::eliminateDense(const FrontLayout& layout, int s, Eigen::Map<Eigen::MatrixXd>& S) {
  Split& x = splits_[s];
  const int r = layout.fronts[s].handed, a = x.slots, q = x.rest;
  Eigen::Map<Eigen::MatrixXd> K(x.storage.data() + splits_[x.pattern].dense_offset, a + q + r, a + q);
  if (a > 0) {
    Eigen::Ref<Eigen::MatrixXd> Y = K.topLeftCorner(a, a);
    Y.triangularView<Eigen::Lower>() = -Y;  // the slots' pivots are negative
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Y);
    if (llt.info() != Eigen::Success) return false;
    if (q + r > 0) {
      auto W = K.bottomLeftCorner(q + r, a);
      Y.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(W);
      if (q > 0) K.bottomRightCorner(q + r, q).noalias() += W * W.topRows(q).transpose();
    }
  }
  if (q > 0) {
    Eigen::Ref<Eigen::MatrixXd> A = K.block(a, a, q, q);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(A);
    if (llt.info() != Eigen::Success) return false;
    if (r > 0) {
      auto W = K.bottomRightCorner(r, q);
      A.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(W);
    }
  }
  if (r > 0 && a + q > 0) {
    // S + W_a W_aᵀ − W_q W_qᵀ as one product: the handed rows [W_a W_q]
    // times their copy with the slots' columns negated.
    const auto handed = K.bottomRows(r);
    Eigen::Map<Eigen::MatrixXd> negated(x.handed_rows.data(), r, a + q);
    negated.leftCols(a) = -handed.leftCols(a);
    negated.rightCols(q) = handed.rightCols(q);
    S.triangularView<Eigen::Lower>() -= handed * negated.transpose();
  }
  return true;
}

void SplitFronts::solve(const FrontLayout& layout, Eigen::VectorXd& b, const Eigen::VectorXd* c, Eigen::VectorXd* y) {
  const int count = static_cast<int>(splits_.size());
  for (int s = 0; s < count; ++s) solveForward(layout, s, b, c);
  for (int s = count; s-- > 0;) solveBackward(layout, s, y);
  layout.unload(b, [&](int s, int i) { return splits_[s].by_position[i]; });
}

// Front s's part of the forward substitution: the blocks, then the slots
// and the rest of the pivots, leaving what it hands on in dense_work.
void SplitFronts::solveForward(const FrontLayout& layout, int s, const Eigen::VectorXd& b, const Eigen::VectorXd* c) {
  const FrontVariables& f = layout.fronts[s];
  Split& x = splits_[s];
  const Split& m = splits_[x.pattern];  // its index arrays
  const int p = f.pivots, r = f.handed, a = x.slots, q = x.rest, dense = a + q + r;
  Eigen::VectorXd& t = x.by_position;
  const Split* before = s > 0 ? &splits_[s - 1] : nullptr;
  layout.loadFront(s, b, before ? before->dense_work.data() + before->slots + before->rest : nullptr, t);
  Eigen::VectorXd& dw = x.dense_work;
  for (int k = 0; k < a; ++k) dw[k] = c ? (*c)[x.slot_rows[k]] : 0.0;
  for (int i = 0; i < p + r; ++i) {
    const int block = m.position_block[i];
    if (block < 0) dw[m.position_index[i]] = t[i];
    else x.block_work[m.blocks[block].work + m.position_index[i]] = t[i];
  }
  for (const Block& block : m.blocks) {
    const int cb = block.size, nb = static_cast<int>(block.neighbours.size()), ld = cb + nb;
    const double* B = x.storage.data() + block.offset;
    double* z = x.block_work.data() + block.work;
    for (int k = 0; k < cb; ++k) {
      z[k] /= B[k + k * ld];
      for (int i = k + 1; i < cb; ++i) z[i] -= B[i + k * ld] * z[k];
      for (int i = 0; i < nb; ++i) dw[block.neighbours[i]] -= B[cb + i + k * ld] * z[k];
    }
  }
  Eigen::Map<Eigen::MatrixXd> K(x.storage.data() + m.dense_offset, dense, a + q);
  if (a > 0) {
    auto zy = dw.head(a);
    K.topLeftCorner(a, a).triangularView<Eigen::Lower>().solveInPlace(zy);
    if (q + r > 0) dw.tail(q + r).noalias() += K.bottomLeftCorner(q + r, a) * zy;
  }
  if (q > 0) {
    auto zq = dw.segment(a, q);
    K.block(a, a, q, q).triangularView<Eigen::Lower>().solveInPlace(zq);
    if (r > 0) dw.tail(r).noalias() -= K.bottomRightCorner(r, q) * zq;
  }
}

// Front s's part of the backward substitution, from what front s + 1
// solved for the handed positions; the slots give the kept rows' y.
void SplitFronts::solveBackward(const FrontLayout& layout, int s, Eigen::VectorXd* y) {
  const FrontVariables& f = layout.fronts[s];
  Split& x = splits_[s];
  const Split& m = splits_[x.pattern];  // its index arrays
  const int p = f.pivots, r = f.handed, a = x.slots, q = x.rest, dense = a + q + r;
  Eigen::VectorXd& dw = x.dense_work;
  if (r > 0 && s + 1 < static_cast<int>(splits_.size()))
    for (int i = 0; i < r; ++i) dw[a + q + i] = splits_[s + 1].by_position[f.next[i]];
  Eigen::Map<Eigen::MatrixXd> K(x.storage.data() + m.dense_offset, dense, a + q);
  if (q > 0) {
    auto xq = dw.segment(a, q);
    if (r > 0) xq.noalias() -= K.bottomRightCorner(r, q).transpose() * dw.tail(r);
    K.block(a, a, q, q).triangularView<Eigen::Lower>().transpose().solveInPlace(xq);
  }
  if (a > 0) {
    auto xy = dw.head(a);
    xy = -xy;
    if (q + r > 0) xy.noalias() += K.bottomLeftCorner(q + r, a).transpose() * dw.tail(q + r);
    K.topLeftCorner(a, a).triangularView<Eigen::Lower>().transpose().solveInPlace(xy);
  }
  for (const Block& block : m.blocks) {
    const int cb = block.size, nb = static_cast<int>(block.neighbours.size()), ld = cb + nb;
    const double* B = x.storage.data() + block.offset;
    double* z = x.block_work.data() + block.work;
    for (int k = cb; k-- > 0;) {
      double v = z[k];
      for (int i = 0; i < nb; ++i) v -= B[cb + i + k * ld] * dw[block.neighbours[i]];
      for (int i = k + 1; i < cb; ++i) v -= B[i + k * ld] * z[i];
      z[k] = v / B[k + k * ld];
    }
  }
  if (y)
    for (int k = 0; k < a; ++k) (*y)[x.slot_rows[k]] = dw[k];
  Eigen::VectorXd& t = x.by_position;
  for (int i = 0; i < p + r; ++i) {
    const int block = m.position_block[i];
    t[i] = block < 0 ? dw[m.position_index[i]] : x.block_work[m.blocks[block].work + m.position_index[i]];
  }
}

}  // namespace kleg
