#pragma once
/// The rows of g as solvers that take equalities and one-sided inequalities
/// apart see them (NLopt's two vector constraints, Ceres' penalty terms): a
/// row with g_l == g_u is the equality c = g − g_u = 0; each finite side of
/// any other row is one inequality, c = g − g_u ≤ 0 or c = g_l − g ≤ 0. A row
/// free on both sides is left out.

#include <vector>

#include "kleg/core/nlp/problem.h"

namespace kleg {

struct ConstraintSide {
  enum class Kind { kEquality, kUpper, kLower };
  Kind kind = Kind::kEquality;
  int row = 0;
  double bound = 0.0;  ///< g_u, or g_l for a lower side

  /// ∂c/∂g.
  double sign() const { return kind == Kind::kLower ? -1.0 : 1.0; }
  /// c at the row's value g.
  double value(double g) const { return sign() * (g - bound); }
};

struct ConstraintRows {
  std::vector<ConstraintSide> equalities;    ///< in row order
  std::vector<ConstraintSide> inequalities;  ///< in row order, a row's upper side before its lower one
};

ConstraintRows splitConstraintRows(const Problem& problem);

}  // namespace kleg
