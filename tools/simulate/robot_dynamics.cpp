#include "kleg/tools/simulate/robot_dynamics.h"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/spatial.hpp>

#include "kleg/core/input/error.h"
#include "kleg/tools/simulate/simulation_plan.h"
#include "kleg/tools/simulate/urdf_model.h"
#include "kleg/tools/simulate/whole_body_controller.h"

namespace kleg::simulate {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct RobotDynamics::Impl {
  pinocchio::Model model;
  pinocchio::Data data;
  int nj = 0, legs = 0;
  std::vector<int> joint_q, joint_v;        ///< [nj] each plan joint's index in Pinocchio's q and v
  std::vector<pinocchio::FrameIndex> foot;  ///< [K]
  VectorXd q, v, zero;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J6;

  Impl(const SimulationPlan& plan, const std::string& urdf_path) {
    buildUrdfModel(urdf_path, SourceLocation{plan.path, 0}, model);
    data = pinocchio::Data(model);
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
    v = VectorXd::Zero(model.nv);
    zero = VectorXd::Zero(model.nv);
    J6.resize(6, model.nv);
  }

  void setConfiguration(const std::array<double, 7>& base, const std::vector<double>& joints) {
    for (int x = 0; x < 7; ++x) q[x] = base[x];
    for (int j = 0; j < nj; ++j) q[joint_q[j]] = joints[j];
  }
};

RobotDynamics::RobotDynamics(const SimulationPlan& plan, const std::string& urdf_path)
    : impl_(std::make_unique<Impl>(plan, urdf_path)) {}

RobotDynamics::~RobotDynamics() = default;

int RobotDynamics::nv() const { return impl_->model.nv; }

const std::vector<int>& RobotDynamics::jointV() const { return impl_->joint_v; }

std::vector<Vector3d> RobotDynamics::feetAt(const std::array<double, 7>& base, const std::vector<double>& joints) {
  Impl& r = *impl_;
  r.setConfiguration(base, joints);
  pinocchio::framesForwardKinematics(r.model, r.data, r.q);
  std::vector<Vector3d> feet;
  for (int k = 0; k < r.legs; ++k) feet.push_back(r.data.oMf[r.foot[k]].translation());
  return feet;
}

void RobotDynamics::evaluate(const RobotState& state, DynamicsTerms& terms) {
  Impl& r = *impl_;
  const pinocchio::Model& model = r.model;
  pinocchio::Data& data = r.data;
  const int nv = model.nv;

  // The state in Pinocchio's terms: its free-flyer's v is in the base frame.
  r.setConfiguration(state.base, state.q);
  const Eigen::Quaterniond orientation(state.base[6], state.base[3], state.base[4], state.base[5]);
  const Matrix3d R = orientation.normalized().toRotationMatrix();
  r.v.head<3>() = R.transpose() * Vector3d(state.linear[0], state.linear[1], state.linear[2]);
  r.v.segment<3>(3) = Vector3d(state.angular[0], state.angular[1], state.angular[2]);
  for (int j = 0; j < r.nj; ++j) r.v[r.joint_v[j]] = state.dq[j];

  // Kinematics with v̇ = 0: the drift terms J̇ v of the CoM and the feet.
  pinocchio::centerOfMass(model, data, r.q, r.v, r.zero);
  pinocchio::updateFramePlacements(model, data);
  terms.com = data.com[0];
  terms.com_velocity = data.vcom[0];
  terms.com_drift = data.acom[0];
  terms.foot_position.resize(r.legs);
  terms.foot_velocity.resize(r.legs);
  terms.foot_drift.resize(r.legs);
  for (int k = 0; k < r.legs; ++k) {
    terms.foot_position[k] = data.oMf[r.foot[k]].translation();
    terms.foot_velocity[k] =
        pinocchio::getFrameVelocity(model, data, r.foot[k], pinocchio::LOCAL_WORLD_ALIGNED).linear();
    terms.foot_drift[k] =
        pinocchio::getFrameClassicalAcceleration(model, data, r.foot[k], pinocchio::LOCAL_WORLD_ALIGNED).linear();
  }
  // crba for a Ref is the one libpinocchio_default instantiates; for a
  // VectorXd it would compile both of its conventions here.
  pinocchio::crba(model, data, Eigen::Ref<const VectorXd>(r.q));
  data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
  terms.M = data.M;
  pinocchio::nonLinearEffects(model, data, r.q, r.v);
  terms.nle = data.nle;
  pinocchio::computeJointJacobians(model, data, r.q);
  terms.Jfoot.resize(3 * r.legs, nv);
  for (int k = 0; k < r.legs; ++k) {
    r.J6.setZero();
    pinocchio::getFrameJacobian(model, data, r.foot[k], pinocchio::LOCAL_WORLD_ALIGNED, r.J6);
    terms.Jfoot.middleRows<3>(3 * k) = r.J6.topRows<3>();
  }
  terms.Jcom = pinocchio::jacobianCenterOfMass(model, data, r.q, false);
}

Vector3d rotationLog(const Matrix3d& rotation) { return pinocchio::log3(rotation); }

}  // namespace kleg::simulate
