#pragma once
/// The multipliers of the swing rows the first guess holds at a bound.
///
/// P^z of an optimized swing foot enters the swing smoothness cost, its
/// clearance row and its reach box, nothing else. The guess's heights are the
/// least-acceleration profile over the clearance and under the box (the
/// terrain pass's swingGuess), so where the guess holds one of those rows at
/// its bound the cost's gradient along P^z is that row's multiplier, and
/// elsewhere the gradient is zero. Handed to the solver with the guess
/// (Problem::initialMultipliers), it lets kleg-ipm start those rows near
/// their multipliers at the optimum instead of at μ/slack, which are far
/// apart on fine grids (the multipliers grow as 1/Δt).

#include <Eigen/Core>

#include "kleg/core/model/layout.h"
#include "kleg/core/nlp/problem.h"

namespace kleg {

/// y per row of `problem` at its initial guess: −∂f/∂P^z ÷ ∂g_r/∂P^z for
/// each swing foot's P^z, on the row r through it whose bound that gradient
/// presses against and which the guess holds (within twice
/// kSwingGuessMargin; the nearest, where two are); zero on every other row.
/// Zero throughout without optimized swings.
Eigen::VectorXd swingMultipliers(const Problem& problem, const Layout& layout);

}  // namespace kleg
