// The split form of StagedKkt's fronts. M = H + diag(d) + Jᵀ diag(w) J is
// the Schur complement of the quasi-definite matrix
//
//   [ H + diag(d) + J_cᵀ w_c J_c    J_sᵀ       ]
//   [ J_s                          −diag(1/w_s) ],
//
// so M u = b is solved with it for (u, ·) = (b, 0). The rows kept (s) are
// those with many entries: condensed, each would join all its variables in
// one dense block (the momentum rows join every contact force of a stage).
// Kept, the pivots they alone join fall into small groups — the forces of
// one leg — that are eliminated first as blocks of their own; the slots
// and the remaining pivots follow as one dense matrix, the slots with
// negative pivots. Every pivot has the sign its kind demands exactly when M
// is positive definite and the blocks are positive definite on their own.

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "kleg/solvers/ipm/staged_kkt.h"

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

void StagedKkt::analyseSplit(FrontForm form) {
  const int stages = static_cast<int>(layout_.fronts.size());
  std::vector<Split> splits(static_cast<std::size_t>(stages));
  double condensed_cost = 0.0, split_cost = 0.0;
  for (int s = 0; s < stages; ++s) {
    const FrontVariables& f = layout_.fronts[s];
    Split& x = splits[s];
    const int p = f.pivots, r = f.handed, size = p + r;
    condensed_cost += frontCost(p, r);
    const auto rowEntries = [&](int row) { return layout_.row_start[row + 1] - layout_.row_start[row]; };
    for (int e = layout_.front_rows[s]; e < layout_.front_rows[s + 1]; ++e) {
      const int row = layout_.rows_by_front[e];
      (rowEntries(row) >= kKeptRowEntries ? x.slot_rows : x.condensed_rows).push_back(row);
    }
    const int a = x.slots = static_cast<int>(x.slot_rows.size());

    // The pivots the Schur complement handed in joins (the stage's states)
    // stay dense; the others fall into groups joined by Hessian entries and
    // condensed rows.
    std::vector<char> handed_in(static_cast<std::size_t>(p), 0);
    if (s > 0)
      for (int i : layout_.fronts[s - 1].next)
        if (i < p) handed_in[i] = 1;
    std::vector<int> parent(static_cast<std::size_t>(p));
    std::iota(parent.begin(), parent.end(), 0);
    const auto join = [&](int i, int j) {
      if (i < p && j < p && !handed_in[i] && !handed_in[j]) parent[findRoot(parent, i)] = findRoot(parent, j);
    };
    for (int e = layout_.front_hessian[s]; e < layout_.front_hessian[s + 1]; ++e)
      join(layout_.hessian_positions[e][0], layout_.hessian_positions[e][1]);
    for (int row : x.condensed_rows)
      for (int e = layout_.row_start[row]; e < layout_.row_start[row + 1]; ++e)
        for (int g = e + 1; g < layout_.row_start[row + 1]; ++g) join(layout_.row_position[e], layout_.row_position[g]);
    std::vector<int> group_size(static_cast<std::size_t>(p), 0);
    for (int i = 0; i < p; ++i) ++group_size[findRoot(parent, i)];

    // Dense indices: slots, the pivots in no block, the handed positions.
    x.position_block.assign(static_cast<std::size_t>(size), -1);
    x.position_index.assign(static_cast<std::size_t>(size), -1);
    std::vector<int> block_of_root(static_cast<std::size_t>(p), -1);
    int block_values = 0;
    for (int i = 0; i < p; ++i) {
      const int root = findRoot(parent, i);
      if (handed_in[i] || group_size[root] > kLargestBlock) continue;
      if (block_of_root[root] < 0) {
        block_of_root[root] = static_cast<int>(x.blocks.size());
        x.blocks.emplace_back();
      }
      Block& block = x.blocks[block_of_root[root]];
      x.position_block[i] = block_of_root[root];
      x.position_index[i] = block.size++;
    }
    for (int i = 0; i < p; ++i)
      if (x.position_block[i] < 0) x.position_index[i] = a + x.rest++;
    const int q = x.rest, dense = a + q + r;
    for (int i = p; i < size; ++i) x.position_index[i] = a + q + (i - p);
    for (Block& block : x.blocks) block.work = block_values, block_values += block.size;

    // Each block's neighbours: the dense indices it meets.
    const int slot_node = size;  // node slot_node + k is slot k; nodes below are front positions
    const auto denseIndex = [&](int node) { return node >= slot_node ? node - slot_node : x.position_index[node]; };
    const auto blockOf = [&](int node) { return node >= slot_node ? -1 : x.position_block[node]; };
    std::vector<std::vector<int>> neighbour_of(x.blocks.size(), std::vector<int>(static_cast<std::size_t>(dense), -1));
    const auto meet = [&](int u, int v) {
      const int bu = blockOf(u), bv = blockOf(v);
      if (bu >= 0 && bv != bu) neighbour_of[bu][denseIndex(v)] = 0;
      if (bv >= 0 && bu != bv) neighbour_of[bv][denseIndex(u)] = 0;
    };
    for (int e = layout_.front_hessian[s]; e < layout_.front_hessian[s + 1]; ++e)
      meet(layout_.hessian_positions[e][0], layout_.hessian_positions[e][1]);
    for (int row : x.condensed_rows)
      for (int e = layout_.row_start[row]; e < layout_.row_start[row + 1]; ++e)
        for (int g = e + 1; g < layout_.row_start[row + 1]; ++g) meet(layout_.row_position[e], layout_.row_position[g]);
    for (int k = 0; k < a; ++k) {
      const int row = x.slot_rows[k];
      for (int e = layout_.row_start[row]; e < layout_.row_start[row + 1]; ++e) meet(slot_node + k, layout_.row_position[e]);
    }
    if (s > 0) {
      const FrontVariables& before = layout_.fronts[s - 1];
      for (int j = 0; j < before.handed; ++j)
        for (int i = j + 1; i < before.handed; ++i) meet(before.next[i], before.next[j]);
    }
    int offset = 0;
    for (std::size_t b = 0; b < x.blocks.size(); ++b) {
      Block& block = x.blocks[b];
      for (int d = 0; d < dense; ++d)
        if (neighbour_of[b][d] == 0) {
          neighbour_of[b][d] = block.size + static_cast<int>(block.neighbours.size());
          block.neighbours.push_back(d);
        }
      const int nb = static_cast<int>(block.neighbours.size());
      block.offset = offset;
      offset += (block.size + nb) * block.size;
      split_cost += frontCost(block.size, nb);
    }
    x.dense_offset = offset;
    x.storage.assign(static_cast<std::size_t>(offset + dense * (a + q)), 0.0);
    split_cost += frontCost(a + q, r);

    // Where the value joining two nodes lands.
    const auto denseTo = [&](int du, int dv) {
      const int hi = std::max(du, dv), lo = std::min(du, dv);
      return lo < a + q ? (x.dense_offset + hi + lo * dense) << 1 : (((hi - a - q) + (lo - a - q) * r) << 1) | 1;
    };
    const auto pairTo = [&](int u, int v) {
      const int bu = blockOf(u), bv = blockOf(v);
      if (bu < 0 && bv < 0) return denseTo(denseIndex(u), denseIndex(v));
      if (bu < 0) std::swap(u, v);
      const int b = std::max(bu, bv);
      const Block& block = x.blocks[b];
      const int rows = block.size + static_cast<int>(block.neighbours.size());
      const int lu = x.position_index[u];
      const int lv = blockOf(v) == b ? x.position_index[v] : neighbour_of[b][denseIndex(v)];
      return (lv >= block.size ? block.offset + lv + lu * rows
                               : block.offset + std::max(lu, lv) + std::min(lu, lv) * rows)
             << 1;
    };
    for (int e = layout_.front_hessian[s]; e < layout_.front_hessian[s + 1]; ++e)
      x.hessian_to.push_back(pairTo(layout_.hessian_positions[e][0], layout_.hessian_positions[e][1]));
    for (int i = 0; i < p; ++i) x.diagonal_to.push_back(pairTo(i, i));
    for (int row : x.condensed_rows)
      for (int e = layout_.row_start[row]; e < layout_.row_start[row + 1]; ++e)
        for (int g = e; g < layout_.row_start[row + 1]; ++g) x.pair_to.push_back(pairTo(layout_.row_position[e], layout_.row_position[g]));
    for (int k = 0; k < a; ++k) {
      x.slot_to.push_back(pairTo(slot_node + k, slot_node + k));
      const int row = x.slot_rows[k];
      for (int e = layout_.row_start[row]; e < layout_.row_start[row + 1]; ++e)
        x.entry_to.push_back(pairTo(slot_node + k, layout_.row_position[e]));
    }
    if (s > 0) {
      const FrontVariables& before = layout_.fronts[s - 1];
      for (int j = 0; j < before.handed; ++j)
        for (int i = j; i < before.handed; ++i) x.from_before.push_back(pairTo(before.next[i], before.next[j]));
    }
    for (Block& block : x.blocks) {
      const int nb = static_cast<int>(block.neighbours.size());
      for (int j = 0; j < nb; ++j)
        for (int i = j; i < nb; ++i) block.update_to.push_back(denseTo(block.neighbours[i], block.neighbours[j]));
    }
    x.dense_work.setZero(dense);
    x.handed_rows.assign(static_cast<std::size_t>(r * (a + q)), 0.0);
    x.block_work.setZero(block_values);
    x.by_position.setZero(size);
  }
  // Split where it pays: blocks and slots cost less than the fronts.
  if (form == FrontForm::kSplit || (form == FrontForm::kCheapest && split_cost < 0.8 * condensed_cost)) {
    splits_ = std::move(splits);
    shareIndexArrays();
    for (const Split& x : splits_)
      for (int row : x.slot_rows) row_slot_[row] = 1;
  }
}

void StagedKkt::shareIndexArrays() {
  // Fronts of the same shape (a contact run's stages) would each hold the
  // same index arrays; one copy of each keeps the factorization's reads in
  // cache.
  const auto same = [](const Split& u, const Split& v) {
    const auto sameBlocks = [&] {
      if (u.blocks.size() != v.blocks.size()) return false;
      for (std::size_t b = 0; b < u.blocks.size(); ++b) {
        const Block &bu = u.blocks[b], &bv = v.blocks[b];
        if (bu.size != bv.size || bu.offset != bv.offset || bu.work != bv.work || bu.neighbours != bv.neighbours ||
            bu.update_to != bv.update_to)
          return false;
      }
      return true;
    };
    return u.slots == v.slots && u.rest == v.rest && u.dense_offset == v.dense_offset &&
           u.hessian_to == v.hessian_to && u.diagonal_to == v.diagonal_to && u.pair_to == v.pair_to &&
           u.entry_to == v.entry_to && u.slot_to == v.slot_to && u.from_before == v.from_before &&
           u.position_block == v.position_block && u.position_index == v.position_index && sameBlocks();
  };
  std::vector<int> owners;
  for (int s = 0; s < static_cast<int>(splits_.size()); ++s) {
    Split& x = splits_[s];
    x.pattern = s;
    for (int o : owners)
      if (same(splits_[o], x)) {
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

bool StagedKkt::factorSplit(const double* hessian, const double* jacobian, const Eigen::VectorXd& diagonal,
                            const Eigen::VectorXd& row_weight) {
  int current = 0;
  for (std::size_t s = 0; s < layout_.fronts.size(); ++s) {
    const FrontVariables& f = layout_.fronts[s];
    Split& x = splits_[s];
    const Split& m = splits_[x.pattern];  // its index arrays
    const int p = f.pivots, r = f.handed, a = x.slots, q = x.rest, dense = a + q + r;
    double* storage = x.storage.data();
    Eigen::Map<Eigen::MatrixXd> S(schur_[current].data(), r, r);
    std::fill(x.storage.begin(), x.storage.end(), 0.0);
    S.triangularView<Eigen::Lower>().setZero();
    double* schur = S.data();
    double* const base[2] = {storage, schur};
    const auto add = [&](int to, double value) { base[to & 1][to >> 1] += value; };

    const int first_hessian = layout_.front_hessian[s];
    for (int e = first_hessian; e < layout_.front_hessian[s + 1]; ++e)
      add(m.hessian_to[e - first_hessian], hessian[layout_.hessian_by_front[e]]);
    for (int i = 0; i < p; ++i) add(m.diagonal_to[i], diagonal[f.variables[i]]);
    const int* to = m.pair_to.data();
    for (int row : x.condensed_rows) {
      const int begin = layout_.row_start[row], count = layout_.row_start[row + 1] - begin;
      const double w = row_weight[row];
      if (w == 0.0) {
        to += count * (count + 1) / 2;
        continue;
      }
      for (int e = 0; e < count; ++e) {
        const double we = w * jacobian[layout_.row_entry[begin + e]];
        for (int g = e; g < count; ++g) add(*to++, we * jacobian[layout_.row_entry[begin + g]]);
      }
    }
    to = m.entry_to.data();
    for (int k = 0; k < a; ++k) {
      const int row = x.slot_rows[k];
      const int begin = layout_.row_start[row], count = layout_.row_start[row + 1] - begin;
      const double w = row_weight[row];
      add(m.slot_to[k], w == 0.0 ? -1.0 : -1.0 / w);  // a row left out: a slot of its own
      if (w != 0.0)
        for (int e = 0; e < count; ++e) add(to[e], jacobian[layout_.row_entry[begin + e]]);
      to += count;
    }
    if (s > 0) {
      const int br = layout_.fronts[s - 1].handed;
      const double* handed = schur_[1 - current].data();
      to = m.from_before.data();
      for (int j = 0; j < br; ++j)
        for (int i = j; i < br; ++i) add(*to++, handed[i + j * br]);
    }

    // The blocks are a few pivots each: plain loops beat a general kernel.
    for (const Block& block : m.blocks) {
      const int c = block.size, nb = static_cast<int>(block.neighbours.size());
      double* B = storage + block.offset;
      const int* update = block.update_to.data();
      const bool positive = c == 3   ? factorBlock<3>(B, c, nb, update, add)
                            : c == 1 ? factorBlock<1>(B, c, nb, update, add)
                                     : factorBlock<0>(B, c, nb, update, add);
      if (!positive) return false;
    }

    Eigen::Map<Eigen::MatrixXd> K(storage + m.dense_offset, dense, a + q);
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
    current = 1 - current;
  }
  return true;
}

void StagedKkt::solveSplit(Eigen::VectorXd& b, const Eigen::VectorXd* c, Eigen::VectorXd* y) {
  const std::size_t count = layout_.fronts.size();
  for (std::size_t s = 0; s < count; ++s) {
    const FrontVariables& f = layout_.fronts[s];
    Split& x = splits_[s];
    const Split& m = splits_[x.pattern];  // its index arrays
    const int p = f.pivots, r = f.handed, a = x.slots, q = x.rest, dense = a + q + r;
    Eigen::VectorXd& t = x.by_position;
    const Split* bx = s > 0 ? &splits_[s - 1] : nullptr;
    layout_.loadFront(static_cast<int>(s), b, bx ? bx->dense_work.data() + bx->slots + bx->rest : nullptr, t);
    Eigen::VectorXd& dw = x.dense_work;
    for (int k = 0; k < a; ++k) dw[k] = c ? (*c)[x.slot_rows[k]] : 0.0;
    for (int i = 0; i < p + r; ++i) {
      const int block = m.position_block[i];
      if (block < 0) dw[m.position_index[i]] = t[i];
      else x.block_work[m.blocks[block].work + m.position_index[i]] = t[i];
    }
    for (const Block& block : m.blocks) {
      const int c = block.size, nb = static_cast<int>(block.neighbours.size()), ld = c + nb;
      const double* B = x.storage.data() + block.offset;
      double* z = x.block_work.data() + block.work;
      for (int k = 0; k < c; ++k) {
        z[k] /= B[k + k * ld];
        for (int i = k + 1; i < c; ++i) z[i] -= B[i + k * ld] * z[k];
        for (int i = 0; i < nb; ++i) dw[block.neighbours[i]] -= B[c + i + k * ld] * z[k];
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
  for (std::size_t s = count; s-- > 0;) {
    const FrontVariables& f = layout_.fronts[s];
    Split& x = splits_[s];
    const Split& m = splits_[x.pattern];  // its index arrays
    const int p = f.pivots, r = f.handed, a = x.slots, q = x.rest, dense = a + q + r;
    Eigen::VectorXd& dw = x.dense_work;
    if (r > 0 && s + 1 < count)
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
      const int c = block.size, nb = static_cast<int>(block.neighbours.size()), ld = c + nb;
      const double* B = x.storage.data() + block.offset;
      double* z = x.block_work.data() + block.work;
      for (int k = c; k-- > 0;) {
        double v = z[k];
        for (int i = 0; i < nb; ++i) v -= B[c + i + k * ld] * dw[block.neighbours[i]];
        for (int i = k + 1; i < c; ++i) v -= B[i + k * ld] * z[i];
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
  layout_.unload(b, [&](int s, int i) { return splits_[s].by_position[i]; });
}

}  // namespace kleg
