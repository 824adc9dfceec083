#pragma once
/// The primal-dual point of kleg-ipm and the step between two of them
/// (Ipopt's IteratesVector, HPIPM's ocp_qp_sol): one struct each, sized
/// once, so that copying one into another of the same sizes never allocates.

#include <Eigen/Core>

#include "kleg/solvers/ipm/bounds.h"

namespace kleg {

/// How far (g, s) is from the rows: the 1-norm θ of the residuals c(x, s)
/// and the largest of them.
struct Feasibility {
  double theta = 0.0, worst = 0.0;
};

/// (x, s, y, z_L, z_U, v_L, v_U) with the values at (x, s): f, g, the rows'
/// residuals c and their feasibility. A trial point uses x, s, f, g, c and
/// the feasibility alone.
struct Iterate {
  Eigen::VectorXd x, s;    ///< variables; slacks of the inequality rows (0 on others)
  Eigen::VectorXd y;       ///< row multipliers
  Eigen::VectorXd zl, zu;  ///< multipliers of x's lower and upper bounds (0 where none)
  Eigen::VectorXd vl, vu;  ///< multipliers of s's lower and upper bounds (0 where none)
  double f = 0.0;
  Eigen::VectorXd g, c;    ///< the rows' values and residuals c(x, s)
  Feasibility feasibility;

  /// The multiplier of bound b.
  double& z(const Bound& b) { return atBound(b, zl, zu, vl, vu); }
  double z(const Bound& b) const { return atBound(b, zl, zu, vl, vu); }
  /// Sized for n variables and m rows; the multipliers are zero.
  void resize(int n, int m) {
    allocate(n, m);
    zl.setZero(), zu.setZero(), y.setZero(), vl.setZero(), vu.setZero();
  }
  /// Sized for n variables and m rows, every value unset: memory a solve
  /// may never touch (restoration's) costs no page until written.
  void allocate(int n, int m) {
    x.resize(n), zl.resize(n), zu.resize(n);
    s.resize(m), y.resize(m), vl.resize(m), vu.resize(m), g.resize(m), c.resize(m);
  }
};

/// (Δx, Δs, Δy, Δz_L, Δz_U, Δv_L, Δv_U). The parts of variables without
/// bounds and of rows without slacks stay 0.
struct Step {
  Eigen::VectorXd dx, ds, dy, dzl, dzu, dvl, dvu;

  /// The step of bound b's multiplier, and of its gap (±Δx_j or ±Δs_r).
  double& dz(const Bound& b) { return atBound(b, dzl, dzu, dvl, dvu); }
  double dz(const Bound& b) const { return atBound(b, dzl, dzu, dvl, dvu); }
  double dgap(const Bound& b) const { return b.sign * (b.onSlack() ? ds : dx)[b.index]; }

  /// Sized, every value zero.
  void resize(int n, int m) {
    allocate(n, m);
    for (Eigen::VectorXd* v : {&dx, &dzl, &dzu, &ds, &dy, &dvl, &dvu}) v->setZero();
  }
  /// Sized, every value unset (a copy's destination, or memory a solve may
  /// never touch).
  void allocate(int n, int m) {
    dx.resize(n), dzl.resize(n), dzu.resize(n);
    ds.resize(m), dy.resize(m), dvl.resize(m), dvu.resize(m);
  }
};

}  // namespace kleg
