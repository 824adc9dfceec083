#pragma once
/// A named, contiguous range of decision variables with bounds and a start value.

#include <Eigen/Core>
#include <string>

namespace kleg {

struct VariableBlock {
  std::string name;
  int offset = 0;  ///< index of the first variable in x
  int size = 0;
  Eigen::VectorXd lower;    ///< −∞ where unbounded
  Eigen::VectorXd upper;    ///< +∞ where unbounded
  Eigen::VectorXd initial;  ///< the initial guess
  /// Entries per element where the block is a sequence of small vectors (3
  /// for a 3-vector per knot or interval); 0 when the block is one element.
  int element_size = 0;
};

/// A contiguous piece of x: one element of a variable block.
struct VariableRange {
  int offset = 0;
  int size = 0;
};

}  // namespace kleg
