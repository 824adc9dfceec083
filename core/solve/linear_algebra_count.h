#pragma once
/// What a solver's own linear algebra did in one solve, for the solvers that
/// count it (kleg-ipm); zero for the others, whose factorizations happen
/// inside a library. Floating-point operations are counted from the sizes of
/// the dense blocks factored and solved with (a multiply-add is two), not
/// measured; the assembly of the blocks and the evaluations are not in them.

namespace kleg {

struct LinearAlgebraCount {
  int factorizations = 0;         ///< of the Newton matrix, each that succeeded
  int failed_factorizations = 0;  ///< ended at a pivot of the wrong sign (inertia correction): not in the flops
  int solves = 0;                 ///< back-substitutions with a factorization
  double factor_flops = 0.0;      ///< of the factorizations that succeeded
  double solve_flops = 0.0;       ///< of the solves

  double flops() const { return factor_flops + solve_flops; }
};

}  // namespace kleg
