#pragma once
/// The columns of a Problem whose block of the Newton system is diagonal: a
/// free variable with a finite bound, one Jacobian entry and no Hessian
/// entry (an elastic slack of one row, a row's own slack variable). Its
/// equation (Σ_j + δ) Δx_j + J_rj Δy_r = r_j condenses into its row's dual
/// diagonal, D_r += J_rj² / (Σ_j + δ), as a bound condenses into its
/// variable's: the fronts leave the column out, and Δx_j follows from Δy_r
/// after the solve. The full system's inertia is that of the condensed one
/// (Σ_j + δ > 0 is a positive pivot).

#include <vector>

#include "kleg/core/nlp/problem.h"

namespace kleg {

struct DiagonalColumn {
  int column;  ///< the variable j
  int row;     ///< its one row r
  int entry;   ///< J_rj's index in the Jacobian's pattern
};

/// The diagonal columns among the free variables (fixed[j] false) of
/// `problem`, by rising column.
std::vector<DiagonalColumn> diagonalColumns(const Problem& problem, const std::vector<char>& fixed);

/// Per variable: fixed, or the column of one of `columns` — what the fronts leave out.
std::vector<char> leftOutOfFronts(const std::vector<char>& fixed, const std::vector<DiagonalColumn>& columns);

}  // namespace kleg
