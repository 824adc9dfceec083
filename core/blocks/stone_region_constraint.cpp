#include "kleg/core/blocks/stone_region_constraint.h"

#include <stdexcept>

#include "kleg/core/scenario/robot.h"

namespace kleg {
namespace {

int countRows(const std::vector<Stone>& stones) {
  int rows = 0;
  for (const Stone& stone : stones)
    rows += stone.shape == Stone::Shape::circle ? 1 : static_cast<int>(stone.vertices.size());
  return rows;
}

}  // namespace

StoneRegionConstraint::StoneRegionConstraint(const std::vector<int>& footholds, const std::vector<Stone>& stones,
                                             double margin)
    : ConstraintBlock("stone regions", countRows(stones)) {
  if (stones.size() != footholds.size()) throw std::logic_error("one stone per foothold is needed");
  for (std::size_t r = 0; r < stones.size(); ++r) {
    const Stone& stone = stones[r];
    if (!stone.hasRoomFor(margin)) throw std::logic_error("a stone without room inside its margin");
    const int row = static_cast<int>(rows_.size());
    if (stone.shape == Stone::Shape::circle) {
      rows_.push_back({footholds[r], true, stone.center});
      lower_[row] = -kInfinity;
      upper_[row] = (stone.radius - margin) * (stone.radius - margin);
      continue;
    }
    const std::vector<HalfPlane> sides = insetSides(stone.vertices, margin);
    for (std::size_t e = 0; e < sides.size(); ++e) {
      rows_.push_back({footholds[r], false, sides[e].normal});
      lower_[row + static_cast<int>(e)] = sides[e].offset;
      upper_[row + static_cast<int>(e)] = kInfinity;
    }
  }
}

void StoneRegionConstraint::values(const double* x, double* g) const {
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const Row& row = rows_[k];
    const Eigen::Map<const Eigen::Vector2d> S(x + row.foothold);
    g[k] = row.circle ? (S - row.vector).squaredNorm() : row.vector.dot(S);
  }
}

void StoneRegionConstraint::jacobian(const double* x, SparseWriter& jacobian) const {
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const Row& row = rows_[k];
    const Eigen::Vector2d d =
        row.circle ? Eigen::Vector2d(2.0 * (Eigen::Map<const Eigen::Vector2d>(x + row.foothold) - row.vector))
                   : row.vector;
    jacobian.add(static_cast<int>(k), row.foothold, d.x());
    jacobian.add(static_cast<int>(k), row.foothold + 1, d.y());
  }
}

void StoneRegionConstraint::hessian(const double*, const double* multipliers, SparseWriter& hessian) const {
  for (std::size_t k = 0; k < rows_.size(); ++k)
    if (rows_[k].circle) hessian.addDiagonal(rows_[k].foothold, rows_[k].foothold, 2.0 * multipliers[k], 2);
}

RowMeaning StoneRegionConstraint::describeRow(int row) const {
  const Row& r = rows_[static_cast<std::size_t>(row)];
  return r.circle ? variableRow(r.foothold, "‖S_xy − c‖² ≤ (r − margin)² on its stone", "m²")
                  : variableRow(r.foothold, "n·S_xy ≥ b + margin on its stone", "m");
}

}  // namespace kleg
