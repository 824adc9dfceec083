#pragma once
/// The whole-body controller's QP, min ½ xᵀH x + gᵀx subject to A x = b and
/// l ≤ C x ≤ u, solved by ProxQP's dense solver. ProxQP is instantiated in
/// dense_qp.cpp alone, which builds beside the dynamics' Pinocchio
/// (robot_dynamics.cpp).

#include <Eigen/Core>
#include <memory>

namespace kleg::simulate {

class DenseQp {
 public:
  /// A bound this large is none.
  static constexpr double kUnbounded = 1e20;

  /// n variables, n_eq equalities, n_in two-sided inequalities; solved to
  /// an absolute accuracy of 1e-6 in at most 30 (outer) iterations.
  DenseQp(int n, int n_eq, int n_in);
  ~DenseQp();
  DenseQp(const DenseQp&) = delete;
  DenseQp& operator=(const DenseQp&) = delete;

  /// Solves the QP; true when ProxQP reports it solved. `restart`: set it
  /// up afresh (preconditioner, equality-constrained initial guess), for a
  /// QP whose structure changed; else warm-started from the last solution.
  bool solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
             const Eigen::MatrixXd& C, const Eigen::VectorXd& l, const Eigen::VectorXd& u, bool restart);
  /// The last solution.
  const Eigen::VectorXd& x() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kleg::simulate
