#pragma once
/// The smoothness of optimized swings, a QuadraticCost (term "swing"):
///
///   w_P Σ_{j=a..b+1} ‖P_{j+1} − 2 P_j + P_{j−1}‖² / Δt⁴
///
/// per air run a..b, with P_a = S_lift and P_{b+1} = S_touch where the run
/// has them and the ghost knots P_{a−1} = P_a, P_{b+2} = P_{b+1}: the foot
/// lifts and lands at rest. Δt is the nominal step. A run with a knot that
/// has no position (a one-interval run with a free end) adds nothing.

#include "kleg/core/model/layout.h"
#include "kleg/core/nlp/quadratic_cost.h"

namespace kleg {

QuadraticCost swingSmoothnessCost(const Layout& layout, double weight);

}  // namespace kleg
