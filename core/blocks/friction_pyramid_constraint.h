#pragma once
/// The linearised friction pyramid of every contact force, in the surface
/// frame R = [t1 t2 n] at the foothold (docs/model.md):
///
///   μ n·F − t1·F ≥ 0,  μ n·F + t1·F ≥ 0,  μ n·F − t2·F ≥ 0,  μ n·F + t2·F ≥ 0,
///   n·F ≤ f_max  (only when the robot has max_normal_force).
///
/// Each row is a_kᵀ Rᵀ F for a constant a_k, so on uneven ground its
/// derivatives in S come from ∂R and ∂²R of the terrain frame. On flat
/// ground n = e_z, so n·F ≤ f_max is the bound F^z ≤ f_max on the force
/// variable, which solvers handle far more cheaply than a row. Where the
/// terrain's normal is constant, R is too and the rows are linear in F.

#include <memory>
#include <optional>
#include <vector>

#include "kleg/core/blocks/interval_constraint.h"
#include "kleg/core/model/layout.h"
#include "kleg/core/terrain/terrain.h"

namespace kleg {

class FrictionPyramidConstraint : public IntervalConstraint {
 public:
  /// Intervals [first, end) with the legs of `legs` in contact; f_max [N]
  /// only when the robot has one.
  FrictionPyramidConstraint(const Layout& layout, double mu, std::optional<double> max_normal_force,
                            std::shared_ptr<const Terrain> terrain, int first, int end, const std::vector<int>& legs);

  /// Whether n·F ≤ f_max is written as a bound on F^z (n = e_z everywhere) rather than a row.
  static bool normalLimitIsBound(const Terrain& terrain);

 protected:
  void valuesAt(int interval, const double* x, double* g) const override;
  void jacobianAt(int interval, const double* x, int row, SparseWriter& jacobian) const override;
  void hessianAt(int interval, const double* x, const double* multipliers, SparseWriter& hessian) const override;
  /// The leg and the face of its pyramid (or its normal limit) [N].
  RowMeaning describeRowAt(int interval, int r) const override;

 private:
  using Contact = ContactIndex;
  SurfaceFrame frameAt(const double* x, int foothold) const;

  std::shared_ptr<const Terrain> terrain_;
  bool frame_varies_;  // false where the terrain's normal is constant
  SurfaceFrame constant_frame_;  // R when it does not vary
  std::vector<Eigen::Vector3d> rows_;  // a_k
  std::vector<std::vector<Contact>> contacts_;  // per interval
  std::vector<int> legs_;  // in contact, in row order
};

}  // namespace kleg
