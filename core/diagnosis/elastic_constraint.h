#pragma once
/// The rows of the elastic problem (docs/solvers.md, "Diagnosis").
///
/// ElasticConstraint is a block of the plan's problem with slack:
///   l ≤ g(x) − s⁺ + s⁻ ≤ u,  s± ≥ 0,
/// s⁺ only where u is finite and s⁻ only where l is; a row with neither
/// (a hard row) is g(x) itself. It reads the block it wraps, which must
/// outlive it unless it is handed over.
///
/// UpperBoundRows turns variable bounds x_j ≤ u_j into rows, so that they
/// can take slack (F^z ≤ f_max on flat ground).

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

class UpperBoundRows : public ConstraintBlock {
 public:
  /// Row r: x[variables[r]] ≤ upper[r], described as `what` in `unit`.
  UpperBoundRows(std::string name, std::vector<int> variables, const std::vector<double>& upper, std::string what,
                 std::string unit);

  void values(const double* x, double* g) const override;
  void jacobian(const double* x, SparseWriter& jacobian) const override;
  void hessian(const double*, const double*, SparseWriter&) const override {}  // linear
  RowMeaning describeRow(int row) const override;

 private:
  std::vector<int> variables_;
  std::string what_, unit_;
};

}  // namespace kleg
