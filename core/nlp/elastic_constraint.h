#pragma once
/// Rows of a block with slack:
///   l ≤ g(x) − s⁺ + s⁻ ≤ u,  s± ≥ 0,
/// s⁺ only where u is finite and s⁻ only where l is; a row with neither
/// (a hard row) is g(x) itself. With a penalty ρ (s⁺ + s⁻) in the objective
/// it is the row's exact L1 relaxation: for ρ above the row's multiplier a
/// feasible problem keeps its optimum. It reads the block it wraps, which
/// must outlive it unless it is handed over.

#include <memory>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"

namespace kleg {

class ElasticConstraint : public ConstraintBlock {
 public:
  /// `plus[r]`, `minus[r]`: the index in x of s⁺ and s⁻ of row r, −1 where none.
  ElasticConstraint(const ConstraintBlock& original, std::vector<int> plus, std::vector<int> minus);
  /// The same, owning the block it wraps.
  ElasticConstraint(std::unique_ptr<const ConstraintBlock> owned, std::vector<int> plus, std::vector<int> minus);

  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override;
  RowMeaning describeRow(int row) const override { return original_.describeRow(row); }

 private:
  std::unique_ptr<const ConstraintBlock> owned_;
  const ConstraintBlock& original_;
  std::vector<int> plus_, minus_;
};

}  // namespace kleg
