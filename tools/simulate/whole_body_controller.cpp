#include "kleg/tools/simulate/whole_body_controller.h"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <pinocchio/spatial/explog.hpp>
#include <proxsuite/proxqp/dense/dense.hpp>

#include <chrono>
#include <cmath>

#include "kleg/core/input/error.h"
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

constexpr double kUnbounded = 1e20;  ///< ProxQP's "no bound"

Eigen::Quaterniond quaternion(const std::array<double, 7>& base) {
  return Eigen::Quaterniond(base[6], base[3], base[4], base[5]).normalized();
}

Vector3d vec(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

struct WholeBodyController::Impl {
  const SimulationPlan& plan;
  WholeBodyGains gains;
  double mu = 0.0;  ///< of the friction pyramid
  pinocchio::Model model;
  pinocchio::Data data;
  int nv = 0, nj = 0, legs = 0;
  std::vector<int> joint_q, joint_v;                 ///< [nj] each plan joint's index in Pinocchio's q and v
  std::vector<pinocchio::FrameIndex> foot;           ///< [K]
  std::vector<std::vector<Vector3d>> foot_at_knot;   ///< [N+1][K] the plan's foot frames, forward kinematics of its q
  VectorXd q, v, zero;
  MatrixXd H, A, C, J6, Jfoot;
  VectorXd g, b, l, u;
  std::unique_ptr<proxsuite::proxqp::dense::QP<double>> qp;
  std::vector<bool> last_stance;  ///< the contact set of the last QP: none before the first

  Impl(const SimulationPlan& p, const std::string& urdf_path, const SimulateOptions& options)
      : plan(p), gains(options.wbc) {
    mu = pyramidFriction(options.friction.value_or(plan.friction));
    try {
      pinocchio::urdf::buildModel(urdf_path, pinocchio::JointModelFreeFlyer(), model);
    } catch (const std::exception& error) {
      throw InputError(SourceLocation{plan.path, 0}, "robot.urdf", urdf_path + ": " + error.what());
    }
    data = pinocchio::Data(model);

    nv = model.nv;
    nj = static_cast<int>(plan.joints.size());
    legs = static_cast<int>(plan.legs.size());
    for (int j = 0; j < nj; ++j) {
      if (!model.existJointName(plan.joints[j]))
        throw InputError(SourceLocation{plan.path, 0}, "joints.names[" + std::to_string(j) + "]",
                         plan.joints[j] + " is no joint of " + urdf_path);
      const auto& joint = model.joints[model.getJointId(plan.joints[j])];
      joint_q.push_back(joint.idx_q());
      joint_v.push_back(joint.idx_v());
    }
    for (int k = 0; k < legs; ++k) {
      if (!model.existFrame(plan.legs[k].frame))
        throw InputError(SourceLocation{plan.path, 0}, "robot.legs[" + std::to_string(k) + "].frame",
                         plan.legs[k].frame + " is no frame of " + urdf_path);
      foot.push_back(model.getFrameId(plan.legs[k].frame));
    }
    q = pinocchio::neutral(model);
    v = VectorXd::Zero(nv);
    zero = VectorXd::Zero(nv);
    for (std::size_t i = 0; i < plan.q.size(); ++i) {
      setConfiguration(plan.base[i], plan.q[i]);
      pinocchio::framesForwardKinematics(model, data, q);
      std::vector<Vector3d> at_knot;
      for (int k = 0; k < legs; ++k) at_knot.push_back(data.oMf[foot[k]].translation());
      foot_at_knot.push_back(at_knot);
    }
    const int n = nv + 3 * legs, n_eq = 6 + 3 * legs, n_in = 5 * legs + nj;
    qp = std::make_unique<proxsuite::proxqp::dense::QP<double>>(n, n_eq, n_in);
    qp->settings.eps_abs = 1e-6;
    qp->settings.max_iter = 200;
    qp->settings.initial_guess = proxsuite::proxqp::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
    qp->settings.verbose = false;
    H.resize(n, n);
    g.resize(n);
    A.resize(n_eq, n);
    b.resize(n_eq);
    C.resize(n_in, n);
    l.resize(n_in);
    u.resize(n_in);
    J6.resize(6, nv);
    Jfoot.resize(3 * legs, nv);
  }

  void setConfiguration(const std::array<double, 7>& base, const std::vector<double>& joints) {
    for (int x = 0; x < 7; ++x) q[x] = base[x];
    for (int j = 0; j < nj; ++j) q[joint_q[j]] = joints[j];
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
    const int fcol = nv;  // the forces' first column
    const double h = plan.time[i + 1] - plan.time[i];

    // The state in Pinocchio's terms: its free-flyer's v is in the base frame.
    setConfiguration(state.base, state.q);
    const Matrix3d R = quaternion(state.base).toRotationMatrix();
    v.head<3>() = R.transpose() * vec(state.linear);
    v.segment<3>(3) = vec(state.angular);
    for (int j = 0; j < nj; ++j) v[joint_v[j]] = state.dq[j];

    // Kinematics with v̇ = 0: the drift terms J̇ v of the CoM and the feet.
    pinocchio::centerOfMass(model, data, q, v, zero);
    pinocchio::updateFramePlacements(model, data);
    const Vector3d com = data.com[0], com_velocity = data.vcom[0], com_drift = data.acom[0];
    std::vector<Vector3d> foot_position(legs), foot_velocity(legs), foot_drift(legs);
    for (int k = 0; k < legs; ++k) {
      foot_position[k] = data.oMf[foot[k]].translation();
      foot_velocity[k] = pinocchio::getFrameVelocity(model, data, foot[k], pinocchio::LOCAL_WORLD_ALIGNED).linear();
      foot_drift[k] =
          pinocchio::getFrameClassicalAcceleration(model, data, foot[k], pinocchio::LOCAL_WORLD_ALIGNED).linear();
    }
    pinocchio::crba(model, data, q);
    data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
    pinocchio::nonLinearEffects(model, data, q, v);
    pinocchio::computeJointJacobians(model, data, q);
    for (int k = 0; k < legs; ++k) {
      J6.setZero();
      pinocchio::getFrameJacobian(model, data, foot[k], pinocchio::LOCAL_WORLD_ALIGNED, J6);
      Jfoot.middleRows<3>(3 * k) = J6.topRows<3>();
    }
    const MatrixXd& Jcom = pinocchio::jacobianCenterOfMass(model, data, q, false);

    const std::vector<bool>& stance = plan.contact[i];
    H.setZero();
    g.setZero();
    H.diagonal().setConstant(gains.regularisation);

    // CoM: the plan's acceleration (its forces and gravity) with feedback.
    const Vector3d c_ref = (1.0 - a) * vec(plan.com[i]) + a * vec(plan.com[i + 1]);
    const Vector3d c_dot_ref = (vec(plan.com[i + 1]) - vec(plan.com[i])) / h;
    Vector3d c_ddot_ref = vec(plan.gravity);
    for (int k = 0; k < legs; ++k) c_ddot_ref += vec(plan.force[i][k]) / plan.mass;
    VectorXd target = c_ddot_ref + gains.com.kp() * (c_ref - com) + gains.com.kd() * (c_dot_ref - com_velocity) -
                      com_drift;
    addTask(Jcom, 0, target, gains.com_weight);

    // Base orientation on SO(3), in the base frame as v̇'s angular rows.
    const Eigen::Quaterniond q_i = quaternion(plan.base[i]), q_next = quaternion(plan.base[i + 1]);
    const Eigen::Quaterniond q_ref = q_i.slerp(a, q_next);
    const Matrix3d R_ref = q_ref.toRotationMatrix();
    const Vector3d omega_ref = R.transpose() * R_ref *
                               pinocchio::log3(Matrix3d(q_i.toRotationMatrix().transpose() * q_next.toRotationMatrix())) / h;
    target = gains.orientation.kp() * pinocchio::log3(Matrix3d(R.transpose() * R_ref)) +
             gains.orientation.kd() * (omega_ref - v.segment<3>(3));
    addTask(MatrixXd::Identity(3, 3), 3, target, gains.orientation_weight);

    // Swing feet along the plan's foot frames; stance feet's forces near the plan's.
    for (int k = 0; k < legs; ++k) {
      if (stance[k]) {
        addTask(Matrix3d::Identity(), fcol + 3 * k, vec(plan.force[i][k]), gains.force_weight);
        continue;
      }
      const Vector3d p_ref = (1.0 - a) * foot_at_knot[i][k] + a * foot_at_knot[i + 1][k];
      const Vector3d p_dot_ref = (foot_at_knot[i + 1][k] - foot_at_knot[i][k]) / h;
      target = gains.swing.kp() * (p_ref - foot_position[k]) + gains.swing.kd() * (p_dot_ref - foot_velocity[k]) -
               foot_drift[k];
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
    A.topLeftCorner(6, nv) = data.M.topRows(6);
    b.head<6>() = -data.nle.head<6>();
    for (int k = 0; k < legs; ++k) {
      const int row = 6 + 3 * k;
      if (stance[k]) {
        A.block(0, fcol + 3 * k, 6, 3) = -Jfoot.block(3 * k, 0, 3, 6).transpose();
        A.block(row, 0, 3, nv) = Jfoot.middleRows(3 * k, 3);
        // J v̇ = −J̇ v − v/T: a creeping foot is brought to rest in T.
        b.segment<3>(row) = -foot_drift[k] - foot_velocity[k] / gains.contact_time_constant;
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
      C.row(row).head(nv) = data.M.row(c);
      for (int k = 0; k < legs; ++k)
        if (stance[k]) C.block(row, fcol + 3 * k, 1, 3) = -Jfoot.block(3 * k, c, 3, 1).transpose();
      const double limit = plan.effort[j] > 0.0 ? plan.effort[j] : kUnbounded;
      l[row] = -limit - data.nle[c];
      u[row] = limit - data.nle[c];
    }

    // A new contact set changes the QP's structure: the previous solution is
    // a poor start and its preconditioner stale, so start it afresh.
    using proxsuite::proxqp::InitialGuessStatus;
    if (stance != last_stance) {
      qp->settings.initial_guess = InitialGuessStatus::EQUALITY_CONSTRAINED_INITIAL_GUESS;
      qp->init(H, g, A, b, C, l, u);
      qp->solve();
      qp->settings.initial_guess = InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
      last_stance = stance;
    } else {
      qp->update(H, g, A, b, C, l, u);
      qp->solve();
    }
    WholeBodyStep step;
    step.solved = qp->results.info.status == proxsuite::proxqp::QPSolverOutput::PROXQP_SOLVED;
    if (step.solved) {
      const VectorXd& x = qp->results.x;
      // The actuated rows: τ = M_a v̇ + h_a − J_caᵀ f.
      VectorXd joint_torque = data.M.bottomRows(nv - 6) * x.head(nv) + data.nle.tail(nv - 6);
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

WholeBodyStep WholeBodyController::control(const RobotState& state, int interval, double a, std::vector<double>& tau) {
  return impl_->control(state, interval, a, tau);
}

}  // namespace kleg::simulate
