#include "kleg/tools/simulate/dense_qp.h"

#include <proxsuite/proxqp/dense/dense.hpp>

namespace kleg::simulate {

using proxsuite::proxqp::InitialGuessStatus;

struct DenseQp::Impl {
  proxsuite::proxqp::dense::QP<double> qp;
  Impl(int n, int n_eq, int n_in) : qp(n, n_eq, n_in) {}
};

DenseQp::DenseQp(int n, int n_eq, int n_in) : impl_(std::make_unique<Impl>(n, n_eq, n_in)) {
  auto& settings = impl_->qp.settings;
  settings.eps_abs = 1e-6;
  // A step solves in at most 11 outer iterations on the Go2 trot, ANYmal's
  // stairs and the pushed Go2 (docs/simulate.md); one that finds no solution
  // spent 200 of them, 0.2 s, before this limit.
  settings.max_iter = 30;
  settings.initial_guess = InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
  settings.verbose = false;
}

DenseQp::~DenseQp() = default;

bool DenseQp::solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
                    const Eigen::VectorXd& b, const Eigen::MatrixXd& C, const Eigen::VectorXd& l,
                    const Eigen::VectorXd& u, bool restart) {
  auto& qp = impl_->qp;
  if (restart) {
    qp.settings.initial_guess = InitialGuessStatus::EQUALITY_CONSTRAINED_INITIAL_GUESS;
    qp.init(H, g, A, b, C, l, u);
    qp.solve();
    qp.settings.initial_guess = InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
  } else {
    qp.update(H, g, A, b, C, l, u);
    qp.solve();
  }
  return qp.results.info.status == proxsuite::proxqp::QPSolverOutput::PROXQP_SOLVED;
}

const Eigen::VectorXd& DenseQp::x() const { return impl_->qp.results.x; }

}  // namespace kleg::simulate
