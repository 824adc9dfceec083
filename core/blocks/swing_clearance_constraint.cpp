#include "kleg/core/blocks/swing_clearance_constraint.h"

#include <stdexcept>

#include "kleg/core/scenario/robot.h"

namespace kleg {
namespace {

int clearanceRowCount(const Layout& layout) {
  int rows = 0;
  for (const AirRun& run : layout.air_runs)
    for (int j = run.first; j <= run.last + 1; ++j) rows += layout.swingIndex(j, run.leg) >= 0;
  return rows;
}

}  // namespace

SwingClearanceConstraint::SwingClearanceConstraint(const Layout& layout, double clearance,
                                                   std::vector<std::shared_ptr<const HeightField>> fields)
    : ConstraintBlock("swing clearance", clearanceRowCount(layout)), fields_(std::move(fields)) {
  if (fields_.size() != layout.air_runs.size())
    throw std::logic_error("the swing clearance needs one height field per air run");
  for (std::size_t r = 0; r < layout.air_runs.size(); ++r) {
    const AirRun& run = layout.air_runs[r];
    for (int j = run.first; j <= run.last + 1; ++j) {
      const int foot = layout.swingIndex(j, run.leg);
      if (foot < 0) continue;
      const bool window = run.inClearanceWindow(j);
      lower_[static_cast<Eigen::Index>(rows_.size())] = window ? clearance : 0.0;
      upper_[static_cast<Eigen::Index>(rows_.size())] = kInfinity;
      rows_.push_back({foot, j, run.leg, window, fields_[r].get()});
    }
  }
}

void SwingClearanceConstraint::values(const double* x, double* g) const {
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const double* p = x + rows_[k].foot;
    g[k] = p[2] - rows_[k].field->height(p[0], p[1]);
  }
}

void SwingClearanceConstraint::jacobian(const double* x, SparseWriter& J) const {
  // ∂/∂P = (−h̄_x, −h̄_y, 1).
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const double* p = x + rows_[k].foot;
    const Eigen::Vector2d grad = rows_[k].field->gradient(p[0], p[1]);
    const int row = static_cast<int>(k);
    J.add(row, rows_[k].foot + 0, -grad.x());
    J.add(row, rows_[k].foot + 1, -grad.y());
    J.add(row, rows_[k].foot + 2, 1.0);
  }
}

void SwingClearanceConstraint::hessian(const double* x, const double* multipliers, SparseWriter& H) const {
  // ∇² of −μ h̄(P^x, P^y): the horizontal block only.
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const double* p = x + rows_[k].foot;
    H.addSymmetricBlock(rows_[k].foot, -multipliers[k] * rows_[k].field->hessian(p[0], p[1]));
  }
}

RowMeaning SwingClearanceConstraint::describeRow(int row) const {
  const Row& r = rows_[static_cast<std::size_t>(row)];
  RowMeaning meaning;
  meaning.knot = r.knot;
  meaning.leg = r.leg;
  meaning.what = r.window ? "swing foot above the ground by the clearance" : "swing foot above the ground";
  meaning.unit = "m";
  return meaning;
}

}  // namespace kleg
