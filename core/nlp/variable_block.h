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
};

}  // namespace kleg
