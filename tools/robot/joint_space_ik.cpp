#include "kleg/tools/robot/joint_space_ik.h"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/spatial.hpp>

#include <Eigen/Cholesky>
#include <algorithm>

namespace kleg {
namespace {

/// Below this share of the tolerance the IK stops; the margin keeps the
/// reported error inside the tolerance after round-off.
constexpr double kConvergedShare = 1e-2;
/// Levenberg–Marquardt's damping factor on ‖e‖² (Sugihara 2011: damping
/// ∝ ‖e‖² converges quadratically where the target is reachable), its start,
/// its bounds and how it moves after a step that does or does not help.
constexpr double kDampingStart = 1e-3, kDampingLeast = 1e-9, kDampingMost = 1e9, kDampingChange = 10.0;
/// A step that improves ‖e‖² by less than this share of it: the IK has stalled
/// (an unreachable target: the least-squares answer is found).
constexpr double kStalledShare = 1e-12;

Eigen::Vector3d contactOffset(const LegChain& leg) { return Eigen::Vector3d(0.0, 0.0, -leg.foot_radius); }

}  // namespace

WholeBodyIk::WholeBodyIk(const PinocchioRobot& robot, const pinocchio::Model& model, IkSettings settings)
    : model_(model), data_(model), base_(robot.base), legs_(robot.legs), q_stand_(robot.q_stand), settings_(settings) {
  for (int c = 0; c < 6; ++c) columns_.push_back(c);
  for (const LegChain& leg : legs_) columns_.insert(columns_.end(), leg.v_index.begin(), leg.v_index.end());
}

Eigen::VectorXd WholeBodyIk::residual(const Eigen::VectorXd& q, const IkTarget& target) {
  Eigen::VectorXd e(rows());
  e.head<3>() = pinocchio::centerOfMass(model_, data_, q, false) - target.com;  // also the placements
  updateTaskFrames();
  e.segment<3>(3) = pinocchio::log3(target.orientation.transpose() * data_.oMf[base_].rotation());
  for (std::size_t l = 0; l < legs_.size(); ++l)
    e.segment<3>(6 + 3 * static_cast<Eigen::Index>(l)) =
        data_.oMf[legs_[l].foot].translation() + contactOffset(legs_[l]) - target.contact[l];
  return e;
}

Eigen::MatrixXd WholeBodyIk::jacobian(const Eigen::VectorXd& q, const IkTarget& target) {
  const int nv = model_.nv;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(rows(), nv);
  full.topRows<3>() = pinocchio::jacobianCenterOfMass(model_, data_, q, false);  // and every joint's Jacobian
  updateTaskFrames();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, nv);
  // d log₃(R_dᵀ R Exp(ω)) = Jlog₃ dω, ω the base's angular velocity in its own axes.
  pinocchio::getFrameJacobian(model_, data_, base_, pinocchio::LOCAL, J);
  Eigen::Matrix3d Jlog;
  pinocchio::Jlog3(target.orientation.transpose() * data_.oMf[base_].rotation(), Jlog);
  full.middleRows<3>(3) = Jlog * J.bottomRows<3>();
  // The contact point moves as the foot frame's origin: its offset is fixed in world axes.
  for (std::size_t l = 0; l < legs_.size(); ++l) {
    J.setZero();
    pinocchio::getFrameJacobian(model_, data_, legs_[l].foot, pinocchio::LOCAL_WORLD_ALIGNED, J);
    full.middleRows<3>(6 + 3 * static_cast<Eigen::Index>(l)) = J.topRows<3>();
  }
  Eigen::MatrixXd moved(rows(), static_cast<Eigen::Index>(columns_.size()));
  for (std::size_t c = 0; c < columns_.size(); ++c) moved.col(static_cast<Eigen::Index>(c)) = full.col(columns_[c]);
  return moved;
}

void WholeBodyIk::updateTaskFrames() {
  // Only the frames the tasks read: a URDF has a frame per link and joint.
  pinocchio::updateFramePlacement(model_, data_, base_);
  for (const LegChain& leg : legs_) pinocchio::updateFramePlacement(model_, data_, leg.foot);
}

void WholeBodyIk::clampToLimits(Eigen::VectorXd& q) const {
  for (const LegChain& leg : legs_)
    for (int iq : leg.q_index) q[iq] = std::clamp(q[iq], model_.lowerPositionLimit[iq], model_.upperPositionLimit[iq]);
}

Eigen::VectorXd WholeBodyIk::standAt(const Eigen::Vector3d& com, const Eigen::Matrix3d& orientation) {
  Eigen::VectorXd q = q_stand_;
  const Eigen::Vector3d c_s = pinocchio::centerOfMass(model_, data_, q_stand_, false);  // base at the identity
  q.head<3>() = com - orientation * c_s;
  q.segment<4>(3) = Eigen::Quaterniond(orientation).coeffs();
  return q;
}

IkResult WholeBodyIk::solve(const Eigen::VectorXd& guess, const IkTarget& target) {
  IkResult result;
  result.q = guess;
  clampToLimits(result.q);
  Eigen::VectorXd e = residual(result.q, target);
  double cost = e.squaredNorm(), factor = kDampingStart;
  const double converged = kConvergedShare * settings_.tolerance;
  Eigen::VectorXd step = Eigen::VectorXd::Zero(model_.nv);
  for (; result.iterations < settings_.max_iterations; ++result.iterations) {
    if (e.lpNorm<Eigen::Infinity>() < converged) break;
    const Eigen::MatrixXd J = jacobian(result.q, target);
    Eigen::MatrixXd H = J.transpose() * J;
    H.diagonal().array() += settings_.damping + factor * cost;
    const Eigen::VectorXd delta = H.ldlt().solve(-J.transpose() * e);
    for (std::size_t c = 0; c < columns_.size(); ++c) step[columns_[c]] = delta[static_cast<Eigen::Index>(c)];
    Eigen::VectorXd trial = pinocchio::integrate(model_, result.q, step);
    clampToLimits(trial);
    const Eigen::VectorXd e_trial = residual(trial, target);
    const double trial_cost = e_trial.squaredNorm();
    if (trial_cost < cost) {
      const bool stalled = cost - trial_cost < kStalledShare * cost;
      result.q = trial, e = e_trial, cost = trial_cost;
      factor = std::max(factor / kDampingChange, kDampingLeast);
      if (stalled) break;
    } else if ((factor *= kDampingChange) > kDampingMost) {
      break;
    }
  }
  result.error = e.head<3>().norm();
  for (std::size_t l = 0; l < legs_.size(); ++l) {
    result.leg_error.push_back(e.segment<3>(6 + 3 * static_cast<Eigen::Index>(l)).norm());
    result.error = std::max(result.error, result.leg_error.back());
  }
  return result;
}

}  // namespace kleg
