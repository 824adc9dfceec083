#pragma once
/// The profile of least acceleration over floors: the values z_0 … z_n that
/// minimize
///
///   Σ_{k=0..n} (z_{k+1} − 2 z_k + z_{k−1})²,  z_{−1} = z_0, z_{n+1} = z_n,
///
/// (at rest at both ends, as the swing smoothness cost has it) with z_k
/// given at some knots and floor_k ≤ z_k ≤ ceiling_k at the others. A swing guess with
/// this height is what the smoothness cost and the clearance rows ask of
/// the foot, so the solve need not first undo the guess's corners.

#include <optional>
#include <vector>

namespace kleg {

/// `given[k]`: z_k where it is fixed; `floor[k]` and `ceiling[k]`: its
/// least and greatest value elsewhere (±∞ for none; where they cross, the
/// floor wins); all of size n + 1. At least one knot is given (else the
/// profile is not unique): std::invalid_argument. Solved by a primal–dual
/// active set on the pentadiagonal normal equations, O(n) per pass.
std::vector<double> leastAccelerationProfile(const std::vector<std::optional<double>>& given,
                                             const std::vector<double>& floor, const std::vector<double>& ceiling);

}  // namespace kleg
