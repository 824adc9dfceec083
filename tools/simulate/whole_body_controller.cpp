#include "kleg/tools/simulate/whole_body_controller.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>

#include "kleg/tools/simulate/dense_qp.h"
#include "kleg/tools/simulate/robot_dynamics.h"
#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation_plan.h"

namespace kleg::simulate {

double TaskGains::kp() const {
  const double omega = 2.0 * M_PI * frequency;
  return omega * omega;
}

double TaskGains::kd() const { return 4.0 * M_PI * frequency * damping_ratio; }

double pyramidFriction(double mu) { return mu / std::sqrt(2.0); }

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kUnbounded = DenseQp::kUnbounded;

Eigen::Quaterniond quaternion(const std::array<double, 7>& base) {
  return Eigen::Quaterniond(base[6], base[3], base[4], base[5]).normalized();
}

Vector3d vec(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

struct WholeBodyController::Impl {
  const SimulationPlan* followed;  ///< the plan whose references are tracked
  WholeBodyGains gains;
  double mu = 0.0;  ///< of the friction pyramid
  RobotDynamics dynamics;
  DynamicsTerms terms;
  int nv = 0, nj = 0, legs = 0;
  std::vector<int> joint_v;                          ///< [nj] each plan joint's index in v
  std::vector<std::vector<Vector3d>> foot_at_knot;   ///< [N+1][K] the plan's foot frames, forward kinematics of its q
  MatrixXd H, A, C;
  VectorXd g, b, l, u;
  DenseQp qp;
  std::vector<bool> last_stance;  ///< the contact set of the last QP: none before the first

  Impl(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options)
      : followed(&plan),
        gains(options.wbc),
        mu(pyramidFriction(plan.friction)),  // the μ planned for, whatever the ground simulated
        dynamics(plan, urdf_path),
        nv(dynamics.nv()),
        nj(static_cast<int>(plan.joints.size())),
        legs(static_cast<int>(plan.legs.size())),
        joint_v(dynamics.jointV()),
        qp(nv + 3 * legs, 6 + 3 * legs, 5 * legs + nj) {
    follow(plan);
    const int n = nv + 3 * legs, n_eq = 6 + 3 * legs, n_in = 5 * legs + nj;
    H.resize(n, n);
    g.resize(n);
    A.resize(n_eq, n);
    b.resize(n_eq);
    C.resize(n_in, n);
    l.resize(n_in);
    u.resize(n_in);
  }

  void follow(const SimulationPlan& plan) {
    followed = &plan;
    foot_at_knot.clear();
    for (std::size_t i = 0; i < plan.q.size(); ++i) foot_at_knot.push_back(dynamics.feetAt(plan.base[i], plan.q[i]));
  }

  /// Adds weight · ‖S x − target‖² over the columns from `column` (S the rows of `rows`).
  template <typename Rows>
  void addTask(const Eigen::MatrixBase<Rows>& rows, int column, const VectorXd& target, double weight) {
    const int width = static_cast<int>(rows.cols());
    H.block(column, column, width, width).noalias() += weight * rows.transpose() * rows;
    g.segment(column, width).noalias() -= weight * rows.transpose() * target;
  }

  WholeBodyStep control(const RobotState& state, int i, double a, std::vector<double>& tau) {
    const auto start = std::chrono::steady_clock::now();
    const SimulationPlan& plan = *followed;
    const int fcol = nv;  // the forces' first column
    const double h = plan.time[i + 1] - plan.time[i];

    dynamics.evaluate(state, terms);
    const MatrixXd& M = terms.M;
    const VectorXd& nle = terms.nle;
    const MatrixXd& Jfoot = terms.Jfoot;
    const Matrix3d R = quaternion(state.base).toRotationMatrix();

    const std::vector<bool>& stance = plan.contact[i];
    H.setZero();
    g.setZero();
    H.diagonal().setConstant(gains.regularisation);

    // CoM: the plan's acceleration (its forces and gravity) with feedback.
    const Vector3d c_ref = (1.0 - a) * vec(plan.com[i]) + a * vec(plan.com[i + 1]);
    const Vector3d c_dot_ref = (vec(plan.com[i + 1]) - vec(plan.com[i])) / h;
    Vector3d c_ddot_ref = vec(plan.gravity);
    for (int k = 0; k < legs; ++k) c_ddot_ref += vec(plan.force[i][k]) / plan.mass;
    VectorXd target = c_ddot_ref + gains.com.kp() * (c_ref - terms.com) +
                      gains.com.kd() * (c_dot_ref - terms.com_velocity) - terms.com_drift;
    addTask(terms.Jcom, 0, target, gains.com_weight);

    // Base orientation on SO(3), in the base frame as v̇'s angular rows.
    const Eigen::Quaterniond q_i = quaternion(plan.base[i]), q_next = quaternion(plan.base[i + 1]);
    const Eigen::Quaterniond q_ref = q_i.slerp(a, q_next);
    const Matrix3d R_ref = q_ref.toRotationMatrix();
    const Vector3d omega_ref =
        R.transpose() * R_ref * rotationLog(Matrix3d(q_i.toRotationMatrix().transpose() * q_next.toRotationMatrix())) / h;
    const Vector3d angular(state.angular[0], state.angular[1], state.angular[2]);
    target = gains.orientation.kp() * rotationLog(Matrix3d(R.transpose() * R_ref)) +
             gains.orientation.kd() * (omega_ref - angular);
    addTask(MatrixXd::Identity(3, 3), 3, target, gains.orientation_weight);

    // Swing feet along the plan's foot frames; stance feet's forces near the plan's.
    for (int k = 0; k < legs; ++k) {
      if (stance[k]) {
        addTask(Matrix3d::Identity(), fcol + 3 * k, vec(plan.force[i][k]), gains.force_weight);
        continue;
      }
      const Vector3d p_ref = (1.0 - a) * foot_at_knot[i][k] + a * foot_at_knot[i + 1][k];
      const Vector3d p_dot_ref = (foot_at_knot[i + 1][k] - foot_at_knot[i][k]) / h;
      target = gains.swing.kp() * (p_ref - terms.foot_position[k]) +
               gains.swing.kd() * (p_dot_ref - terms.foot_velocity[k]) - terms.foot_drift[k];
      addTask(Jfoot.middleRows(3 * k, 3), 0, target, gains.swing_weight);
    }

    // Posture: the plan's joints, with small weight.
    for (int j = 0; j < nj; ++j) {
      const double q_ref = (1.0 - a) * plan.q[i][j] + a * plan.q[i + 1][j];
      const double dq_ref = (1.0 - a) * plan.dq[i][j] + a * plan.dq[i + 1][j];
      const double ddq_ref = (plan.dq[i + 1][j] - plan.dq[i][j]) / h;
      const int c = joint_v[j];
      const double want = ddq_ref + gains.posture.kp() * (q_ref - state.q[j]) + gains.posture.kd() * (dq_ref - state.dq[j]);
      H(c, c) += gains.posture_weight;
      g[c] -= gains.posture_weight * want;
    }

    // Equalities: the base rows of M v̇ + h = Σ J_cᵀ f; stance feet still, swing feet's forces zero.
    A.setZero();
    b.setZero();
    A.topLeftCorner(6, nv) = M.topRows(6);
    b.head<6>() = -nle.head<6>();
    for (int k = 0; k < legs; ++k) {
      const int row = 6 + 3 * k;
      if (stance[k]) {
        A.block(0, fcol + 3 * k, 6, 3) = -Jfoot.block(3 * k, 0, 3, 6).transpose();
        A.block(row, 0, 3, nv) = Jfoot.middleRows(3 * k, 3);
        // J v̇ = −J̇ v − v/T: a creeping foot is brought to rest in T.
        b.segment<3>(row) = -terms.foot_drift[k] - terms.foot_velocity[k] / gains.contact_time_constant;
      } else {
        A.block(row, fcol + 3 * k, 3, 3).setIdentity();
      }
    }

    // Inequalities: the pyramid, 0 ≤ f_z ≤ max, |τ| ≤ effort.
    C.setZero();
    for (int k = 0; k < legs; ++k) {
      const int row = 5 * k, x = fcol + 3 * k;
      const double sides[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (int s = 0; s < 4; ++s) {
        C(row + s, x) = sides[s][0];
        C(row + s, x + 1) = sides[s][1];
        C(row + s, x + 2) = -mu;
        l[row + s] = -kUnbounded;
        u[row + s] = 0.0;
      }
      C(row + 4, x + 2) = 1.0;
      l[row + 4] = 0.0;
      u[row + 4] = plan.legs[k].max_normal_force > 0.0 ? plan.legs[k].max_normal_force : kUnbounded;
    }
    for (int j = 0; j < nj; ++j) {
      const int row = 5 * legs + j, c = joint_v[j];
      C.row(row).head(nv) = M.row(c);
      for (int k = 0; k < legs; ++k)
        if (stance[k]) C.block(row, fcol + 3 * k, 1, 3) = -Jfoot.block(3 * k, c, 3, 1).transpose();
      const double limit = plan.effort[j] > 0.0 ? plan.effort[j] : kUnbounded;
      l[row] = -limit - nle[c];
      u[row] = limit - nle[c];
    }

    // A new contact set changes the QP's structure: the previous solution is
    // a poor start and its preconditioner stale, so start it afresh.
    const bool restart = stance != last_stance;
    last_stance = stance;
    WholeBodyStep step;
    step.solved = qp.solve(H, g, A, b, C, l, u, restart);
    if (step.solved) {
      const VectorXd& x = qp.x();
      // The actuated rows: τ = M_a v̇ + h_a − J_caᵀ f.
      VectorXd joint_torque = M.bottomRows(nv - 6) * x.head(nv) + nle.tail(nv - 6);
      for (int k = 0; k < legs; ++k)
        if (stance[k])
          joint_torque -= Jfoot.block(3 * k, 6, 3, nv - 6).transpose() * x.segment<3>(fcol + 3 * k);
      tau.resize(nj);
      for (int j = 0; j < nj; ++j) tau[j] = joint_torque[joint_v[j] - 6];
    }
    step.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return step;
  }
};

WholeBodyController::WholeBodyController(const SimulationPlan& plan, const std::string& urdf_path,
                                         const SimulateOptions& options)
    : impl_(std::make_unique<Impl>(plan, urdf_path, options)) {}

WholeBodyController::~WholeBodyController() = default;

void WholeBodyController::follow(const SimulationPlan& plan) { impl_->follow(plan); }

WholeBodyStep WholeBodyController::control(const RobotState& state, int interval, double a, std::vector<double>& tau) {
  return impl_->control(state, interval, a, tau);
}

}  // namespace kleg::simulate
