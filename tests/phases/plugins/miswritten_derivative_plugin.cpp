/// A plugin whose phase type `miswritten` is a stance that adds one row,
/// g = c_z² at its first knot, with its Jacobian written as c_z instead of
/// 2 c_z: what `kleg check --derivatives` must find and name
/// (tests/tools/test_check_derivatives.cpp).
#include <memory>

#include "kleg/core/nlp/constraint_block.h"
#include "kleg/core/problem/problem_builder.h"
#include "kleg/phases/phase_registry.h"
#include "kleg/phases/plugin.h"
#include "kleg/phases/stance_phase.h"

namespace {

class MiswrittenHeight : public kleg::ConstraintBlock {
 public:
  explicit MiswrittenHeight(int height) : ConstraintBlock("miswritten height", 1), height_(height) {
    lower_[0] = 0.0;
    upper_[0] = 1.0;
  }
  void values(const double* x, double* g) const override { g[0] = x[height_] * x[height_]; }
  void jacobian(const double* x, kleg::SparseWriter& jacobian) const override { jacobian.add(0, height_, x[height_]); }
  void hessian(const double*, const double* multipliers, kleg::SparseWriter& hessian) const override {
    hessian.add(height_, height_, 2.0 * multipliers[0]);
  }

 private:
  int height_;  ///< the index of c_z in x
};

class MiswrittenPhase : public kleg::StancePhase {
 public:
  using StancePhase::StancePhase;
  std::string type() const override { return "miswritten"; }

 protected:
  void addExtraBlocks(const kleg::PhaseSpan& span, kleg::ProblemBuilder& builder) const override {
    builder.addConstraint(std::make_unique<MiswrittenHeight>(builder.layout().com + 3 * span.first_interval + 2));
  }
};

}  // namespace

extern "C" void kleg_register_phases(kleg::PhaseRegistry& registry) {
  registry.add("miswritten", "a stance with one row whose Jacobian is wrong",
               [](const kleg::ConfigNode& node, const kleg::Robot&) -> std::unique_ptr<kleg::Phase> {
                 return std::make_unique<MiswrittenPhase>(kleg::phaseDuration(node));
               });
}
