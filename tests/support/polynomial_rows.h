#pragma once
/// Constraint rows of a hand-made problem, Σ a_k x_k + Σ b_k x_k² between
/// bounds, each term on one variable: rows with exact derivatives that the
/// solver tests write in a line.

#include <algorithm>
#include <utility>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/nlp/sparse_writer.h"

namespace kleg::test {

/// Rows Σ a_k x_k + Σ b_k x_k² between bounds, written out term by term.
class PolynomialRows : public ConstraintBlock {
 public:
  struct Term {
    int row, col;
    double linear, square;
  };
  PolynomialRows(std::vector<Term> terms, const std::vector<std::pair<double, double>>& bounds)
      : ConstraintBlock("rows", static_cast<int>(bounds.size())), terms_(std::move(terms)) {
    for (std::size_t r = 0; r < bounds.size(); ++r) lower_[r] = bounds[r].first, upper_[r] = bounds[r].second;
  }
  void values(const double* x, double* g) const override {
    std::fill(g, g + rows(), 0.0);
    for (const Term& t : terms_) g[t.row] += t.linear * x[t.col] + t.square * x[t.col] * x[t.col];
  }
  void jacobian(const double* x, SparseWriter& jacobian) const override {
    for (const Term& t : terms_) jacobian.add(t.row, t.col, t.linear + 2.0 * t.square * x[t.col]);
  }
  void hessian(const double*, const double* multipliers, SparseWriter& hessian) const override {
    for (const Term& t : terms_)
      if (t.square != 0.0) hessian.add(t.col, t.col, 2.0 * t.square * multipliers[t.row]);
  }

 private:
  std::vector<Term> terms_;
};

/// PolynomialRows written row by row: row(terms, lower, upper) numbers the
/// terms' row.
struct RowWriter {
  std::vector<PolynomialRows::Term> terms;
  std::vector<std::pair<double, double>> bounds;
  void operator()(std::vector<PolynomialRows::Term> row_terms, double lo, double hi) {
    for (auto& t : row_terms) t.row = static_cast<int>(bounds.size()), terms.push_back(t);
    bounds.emplace_back(lo, hi);
  }
};

}  // namespace kleg::test
