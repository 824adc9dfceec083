#include "kleg/solvers/constraint_rows.h"

#include <cmath>

namespace kleg {

ConstraintRows splitConstraintRows(const Problem& problem) {
  using Kind = ConstraintSide::Kind;
  ConstraintRows split;
  for (int r = 0; r < problem.constraintCount(); ++r) {
    const double lower = problem.constraintLower()[r];
    const double upper = problem.constraintUpper()[r];
    if (lower == upper) {
      split.equalities.push_back({Kind::kEquality, r, upper});
      continue;
    }
    if (std::isfinite(upper)) split.inequalities.push_back({Kind::kUpper, r, upper});
    if (std::isfinite(lower)) split.inequalities.push_back({Kind::kLower, r, lower});
  }
  return split;
}

}  // namespace kleg
