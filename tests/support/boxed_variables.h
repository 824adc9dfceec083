#pragma once
/// A variable block of `size` scalars in [−bound, bound], starting at zero:
/// the variables of the small hand-made problems the solver tests use.

#include <Eigen/Core>
#include <string>

#include "kleg/core/nlp/variable_block.h"

namespace kleg::test {

inline VariableBlock boxedVariables(const std::string& name, int size, double bound = 10.0) {
  VariableBlock block;
  block.name = name;
  block.size = size;
  block.lower = Eigen::VectorXd::Constant(size, -bound);
  block.upper = Eigen::VectorXd::Constant(size, bound);
  block.initial = Eigen::VectorXd::Zero(size);
  return block;
}

}  // namespace kleg::test
