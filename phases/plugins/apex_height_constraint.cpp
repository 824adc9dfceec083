#include "kleg/phases/plugins/apex_height_constraint.h"

#include "kleg/core/scenario/robot.h"

namespace kleg::plugins {
namespace {

constexpr int kHeightAxis = 2;  ///< z in (x, y, z)

}  // namespace

ApexHeightConstraint::ApexHeightConstraint(std::string name, const Layout& layout, int takeoff_knot, int apex_knot,
                                           double apex)
    : ConstraintBlock(std::move(name), 1),
      takeoff_height_(layout.comIndex(takeoff_knot) + kHeightAxis),
      apex_height_(layout.comIndex(apex_knot) + kHeightAxis) {
  lower_[0] = apex;
  upper_[0] = kInfinity;
}

void ApexHeightConstraint::values(const double* x, double* g) const { g[0] = x[apex_height_] - x[takeoff_height_]; }

void ApexHeightConstraint::jacobian(const double*, SparseWriter& jacobian) const {
  jacobian.add(0, apex_height_, 1.0);
  jacobian.add(0, takeoff_height_, -1.0);
}

void ApexHeightConstraint::hessian(const double*, const double*, SparseWriter&) const {}

RowMeaning ApexHeightConstraint::describeRow(int) const {
  RowMeaning meaning;
  meaning.variable = apex_height_;
  meaning.what = "c_z apex − c_z take-off ≥ apex";
  meaning.unit = "m";
  return meaning;
}

}  // namespace kleg::plugins
