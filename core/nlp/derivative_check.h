#pragma once
/// The analytic derivatives of an assembled problem against central
/// differences, block by block: each constraint block's Jacobian ∂g/∂x and
/// Hessian Σ_r λ_r ∇²g_r (random λ), and the objective's gradient and Hessian,
/// at the initial guess and at random points around it. What Ceres'
/// GradientChecker and Crocoddyl's numdiff models do for their cost
/// functions; `kleg check --derivatives` prints it, and a plugin's tests call
/// it on a problem that holds the plugin's blocks.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kleg/core/nlp/problem.h"

namespace kleg {

struct DerivativeCheckOptions {
  double step = 1e-6;        ///< central-difference step h, in each variable's own unit
  int random_points = 3;     ///< besides the initial guess
  double spread = 0.05;      ///< random points are x₀ ± spread (1 + |x₀|), per variable, within the bounds
  unsigned seed = 1;         ///< of the random points and multipliers
  double tolerance = 1e-6;   ///< largest relative error that passes (see DerivativeError::relative)

  /// Throws std::invalid_argument naming the field when a value is unusable.
  void validate() const;
};

/// The worst entry of one derivative of one block, over every point checked.
struct DerivativeError {
  /// max |analytic − numeric| / (1 + max |numeric|) over the block's entries
  /// at one point, the largest over the points; 0 when the block has no entries.
  double relative = 0.0;
  double analytic = 0.0;  ///< the worst entry's analytic value
  double numeric = 0.0;   ///< and its central difference
  int row = -1;           ///< the worst entry's row, relative to the block (a Hessian's: a variable)
  int variable = -1;      ///< its column: a variable of x
  int point = -1;         ///< 0 for the initial guess, 1… for the random points
};

struct BlockDerivativeCheck {
  std::string block;          ///< the constraint block's name, or kObjectiveName
  std::size_t index = 0;      ///< in Problem::constraintBlocks(); unused for the objective
  int rows = 0;
  DerivativeError jacobian;   ///< ∂g/∂x, or the objective's gradient (row 0)
  DerivativeError hessian;    ///< Σ λ_r ∇²g_r, or ∇²f
};

struct DerivativeCheckReport {
  DerivativeCheckOptions options;
  int points = 0;                            ///< the guess and the random points
  std::vector<BlockDerivativeCheck> blocks;  ///< every constraint block in order, then the objective
  /// The block whose Jacobian or Hessian has the largest relative error.
  const BlockDerivativeCheck* worst() const;
  bool passed() const;  ///< every relative error within options.tolerance
};

/// The name BlockDerivativeCheck gives the objective.
constexpr const char* kObjectiveName = "objective";

/// Checks every block of `problem`; the entries outside a block's declared
/// pattern count too (a derivative the pattern leaves out is an error).
/// Throws std::invalid_argument for unusable options.
DerivativeCheckReport checkDerivatives(const Problem& problem, const DerivativeCheckOptions& options = {});

}  // namespace kleg
