#pragma once
/// A constraint block that breaks once x_0 passes a threshold, and the small
/// problem around it: what the evaluation path must report as a status, and
/// what no solver may let escape as an exception or a crash.

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/nlp/problem.h"
#include "kleg/core/nlp/quadratic_cost.h"
#include "support/boxed_variables.h"

namespace kleg::test {

/// g = x_1² ≤ 4 while x_0 ≤ threshold; beyond it, `where` goes wrong in the
/// way of `fault`.
class FaultyBlock : public ConstraintBlock {
 public:
  enum class Fault { kThrow, kNaN, kExtraEntry };
  enum class Where { kValues, kJacobian, kHessian };

  FaultyBlock(Fault fault, Where where, double threshold)
      : ConstraintBlock("faulty", 1), fault_(fault), where_(where), threshold_(threshold) {
    lower_[0] = -std::numeric_limits<double>::infinity();
    upper_[0] = 4.0;
  }

  void values(const double* x, double* g) const override {
    g[0] = x[1] * x[1];
    if (broken(x, Where::kValues)) g[0] = fail();
  }
  void jacobian(const double* x, SparseWriter& jacobian) const override {
    const bool bad = broken(x, Where::kJacobian);
    jacobian.add(0, 1, bad ? fail() : 2.0 * x[1]);
    if (bad && fault_ == Fault::kExtraEntry) jacobian.add(0, 0, 1.0);
  }
  void hessian(const double* x, const double* multipliers, SparseWriter& hessian) const override {
    const bool bad = broken(x, Where::kHessian);
    hessian.add(1, 1, bad ? fail() : 2.0 * multipliers[0]);
    if (bad && fault_ == Fault::kExtraEntry) hessian.add(0, 0, 1.0);
  }

 private:
  bool broken(const double* x, Where where) const { return where == where_ && x[0] > threshold_; }
  /// Throws, or the value a NaN fault writes (an extra entry writes a good value).
  double fail() const {
    if (fault_ == Fault::kThrow) throw std::runtime_error("faulty block out of its domain");
    return fault_ == Fault::kNaN ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  }

  Fault fault_;
  Where where_;
  double threshold_;
};

/// min ½ (x_0 − 1)² + ½ (x_1 − 0.5)² from x = 0, x in [−10, 10]², with a
/// FaultyBlock: any solver heading for x_0 = 1 passes x_0 = threshold.
inline Problem faultyProblem(FaultyBlock::Fault fault, FaultyBlock::Where where, double threshold = 0.5) {
  const VariableBlock block = boxedVariables("x", 2);
  std::vector<std::unique_ptr<ConstraintBlock>> rows;
  rows.push_back(std::make_unique<FaultyBlock>(fault, where, threshold));
  QuadraticCost cost{"pull", CostTerm::kOther, 1.0, {}, {}};
  const double target[2] = {1.0, 0.5};
  cost.addTracking(0, target, 2);
  return Problem({block}, std::move(rows), {cost});
}

}  // namespace kleg::test
