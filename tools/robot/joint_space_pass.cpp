#include "kleg/tools/robot/joint_space_pass.h"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/spatial.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kleg/core/problem/problem_builder.h"
#include "kleg/tools/robot/joint_space_ik.h"
#include "kleg/tools/robot/pinocchio_robot.h"

namespace kleg {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// R(θ) = R_z(ψ) R_y(ϑ) R_x(φ), θ = (roll φ, pitch ϑ, yaw ψ) (docs/model.md).
Eigen::Matrix3d rotation(const Eigen::Vector3d& theta) {
  return (Eigen::AngleAxisd(theta.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(theta.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// The joints after the free flyer: names, legs, kinds and limits, in v order.
void describeJoints(const PinocchioRobot& robot, JointSpacePlan& out) {
  const pinocchio::Model& model = robot.model;
  const int nj = model.nv - 6;
  out.names = robot.joint_names;
  out.leg.assign(static_cast<std::size_t>(nj), -1);
  out.prismatic.assign(static_cast<std::size_t>(nj), false);
  for (const LegChain& leg : robot.legs) out.legs.push_back(leg.name);
  for (std::size_t l = 0; l < robot.legs.size(); ++l)
    for (int iv : robot.legs[l].v_index) out.leg[static_cast<std::size_t>(iv - 6)] = static_cast<int>(l);
  out.lower = out.upper = out.velocity = out.effort = Eigen::VectorXd::Constant(nj, kNaN);
  for (pinocchio::JointIndex j = 2; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    const auto& joint = model.joints[j];
    for (int k = 0; k < joint.nv(); ++k) {
      const int iv = joint.idx_v() + k, row = iv - 6;
      if (joint.nq() == 1 && joint.nv() == 1) {
        out.lower[row] = model.lowerPositionLimit[joint.idx_q()];
        out.upper[row] = model.upperPositionLimit[joint.idx_q()];
        out.prismatic[static_cast<std::size_t>(row)] = joint.shortname().rfind("JointModelP", 0) == 0;
      }
      // A URDF limit of 0 (or none) is no limit.
      if (model.upperVelocityLimit[iv] > 0.0 && std::isfinite(model.upperVelocityLimit[iv]))
        out.velocity[row] = model.upperVelocityLimit[iv];
      if (model.upperEffortLimit[iv] > 0.0 && std::isfinite(model.upperEffortLimit[iv]))
        out.effort[row] = model.upperEffortLimit[iv];
    }
  }
  for (Eigen::Index r = 0; r < nj; ++r)
    if (!std::isfinite(out.lower[r]) || !std::isfinite(out.upper[r])) out.lower[r] = out.upper[r] = kNaN;
}

void checkInputs(const PinocchioRobot& robot, const Plan& plan, const JointSpaceOptions& options) {
  const std::size_t N = plan.contact.size(), K = robot.legs.size();
  if (plan.com.size() != N + 1 || plan.lin_mom.size() != N + 1 || plan.ang_mom.size() != N + 1 ||
      plan.step.size() != N || plan.force.size() != N || plan.foot.size() != N || plan.external_force.size() != N ||
      plan.final_foot.size() != K || N == 0)
    throw std::invalid_argument("joint space: the plan's knots and intervals do not agree");
  for (std::size_t i = 0; i < N; ++i)
    if (plan.contact[i].size() != K || plan.force[i].size() != K || plan.foot[i].size() != K)
      throw std::invalid_argument("joint space: the plan has " + std::to_string(plan.contact[i].size()) +
                                  " legs at interval " + std::to_string(i) + ", the robot " + std::to_string(K));
  if (plan.orientation.empty() && options.heading.size() != N + 1)
    throw std::invalid_argument("joint space: heading has " + std::to_string(options.heading.size()) +
                                " values for " + std::to_string(N + 1) + " knots");
  if (!plan.orientation.empty() && plan.orientation.size() != N + 1)
    throw std::invalid_argument("joint space: the plan's orientation does not cover its knots");
}

}  // namespace

void JointSpaceOptions::validate() const {
  if (!(ik_tolerance > 0.0)) throw std::invalid_argument("ik_tolerance must be positive");
  if (ik_max_iterations < 1) throw std::invalid_argument("ik_max_iterations must be at least 1");
  if (!(ik_damping >= 0.0)) throw std::invalid_argument("ik_damping must be 0 or more");
  if (!gravity.allFinite()) throw std::invalid_argument("gravity must be finite");
}

JointSpaceOptions jointSpaceOptions(const PlanningProblem& problem) {
  const Scenario& s = *problem.scenario;
  JointSpaceOptions options;
  options.heading = problem.reference.yaw;
  options.final_rest = s.task.final_rest && planWindow(s).reaches_end;
  options.gravity = s.environment.gravityVector();
  return options;
}

JointSpacePlan planInJointSpace(const UrdfRobot& robot, const Plan& plan, const JointSpaceOptions& options) {
  return planInJointSpace(loadPinocchioRobot(robot), plan, options);
}

JointSpacePass::JointSpacePass(const UrdfRobot& robot)
    : robot_(std::make_unique<const PinocchioRobot>(loadPinocchioRobot(robot))) {}

JointSpacePass::~JointSpacePass() = default;

JointSpacePlan JointSpacePass::operator()(const Plan& plan, const JointSpaceOptions& options) const {
  return planInJointSpace(*robot_, plan, options);
}

JointSpacePlan planInJointSpace(const PinocchioRobot& robot, const Plan& plan, const JointSpaceOptions& options) {
  options.validate();
  checkInputs(robot, plan, options);
  pinocchio::Model model = robot.model;  // with the scenario's gravity
  model.gravity = pinocchio::Motion(options.gravity, Eigen::Vector3d::Zero());
  pinocchio::Data data(model);
  const std::size_t N = plan.contact.size(), K = robot.legs.size();
  const int nv = model.nv, nj = nv - 6;

  JointSpacePlan out;
  describeJoints(robot, out);
  out.time = plan.time;
  out.ik_tolerance = options.ik_tolerance;

  // Configurations: each knot's IK from the previous knot's answer.
  WholeBodyIk ik(robot, model, {options.ik_tolerance, options.ik_max_iterations, options.ik_damping});
  std::vector<Eigen::VectorXd> q(N + 1);
  Eigen::VectorXd guess;
  for (std::size_t i = 0; i <= N; ++i) {
    IkTarget target;
    target.com = plan.com[i];
    target.orientation = plan.orientation.empty() ? rotation({0.0, 0.0, options.heading[i]}) : rotation(plan.orientation[i]);
    // Knot N's own feet: P_N where a leg is in the air there, else its foothold.
    target.contact = i < N ? plan.foot[i] : plan.final_foot;
    if (i == 0) guess = ik.standAt(target.com, target.orientation);
    const IkResult result = ik.solve(guess, target);
    q[i] = guess = result.q;
    out.ik_leg_residual.push_back(result.leg_error);
    out.ik_residual.push_back(result.error);
  }

  // v_i = (q_{i+1} ⊖ q_i) / h_i, v_N = 0 at rest (else v_{N−1}); a_i = (v_{i+1} − v_i) / h_i, a_N = 0.
  std::vector<Eigen::VectorXd> v(N + 1), a(N + 1);
  for (std::size_t i = 0; i < N; ++i) v[i] = pinocchio::difference(model, q[i], q[i + 1]) / plan.step[i];
  v[N] = options.final_rest ? Eigen::VectorXd::Zero(nv) : v[N - 1];
  for (std::size_t i = 0; i < N; ++i) a[i] = (v[i + 1] - v[i]) / plan.step[i];
  a[N] = Eigen::VectorXd::Zero(nv);

  const Eigen::VectorXd neutral = pinocchio::neutral(model);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, nv);
  for (std::size_t i = 0; i <= N; ++i) {
    Vector7d base = q[i].head<7>();
    out.base.push_back(base);
    out.q.push_back(pinocchio::difference(model, neutral, q[i]).tail(nj));
    out.dq.push_back(v[i].tail(nj));
    out.ddq.push_back(a[i].tail(nj));

    // Centroidal momentum about the CoM, world axes (Pinocchio's h_G = A_G v).
    const pinocchio::Force& h = pinocchio::computeCentroidalMomentum(model, data, q[i], v[i]);
    Vector6d planned;
    planned << plan.lin_mom[i], plan.ang_mom[i];
    out.momentum_mismatch.push_back((h.toVector() - planned).norm());
    if (i == N) break;

    // τ = RNEA(q, v, a) − Σ_{λ∈C(i)} J_λᵀ F_λ − J_comᵀ F_e, J_λ the foot's
    // material point at the contact point: the frame's origin moved by
    // d = −foot_radius e_z, v_d = v_o + ω × d.
    Eigen::VectorXd tau = pinocchio::rnea(model, data, q[i], v[i], a[i]);
    tau -= pinocchio::jacobianCenterOfMass(model, data, q[i], false).transpose() * plan.external_force[i];
    for (std::size_t leg = 0; leg < K; ++leg) {
      if (!plan.contact[i][leg]) continue;
      J.setZero();
      pinocchio::getFrameJacobian(model, data, robot.legs[leg].foot, pinocchio::LOCAL_WORLD_ALIGNED, J);
      const Eigen::Vector3d d(0.0, 0.0, -robot.legs[leg].foot_radius);
      const Eigen::MatrixXd J_contact = J.topRows<3>() - pinocchio::skew(d) * J.bottomRows<3>();
      tau -= J_contact.transpose() * plan.force[i][leg];
    }
    out.tau.push_back(tau.tail(nj));
    // The free flyer's rows are a wrench at the base origin in base axes:
    // turned to world axes and moved to the CoM.
    const pinocchio::SE3& base_pose = data.oMi[1];
    const Eigen::Vector3d force = base_pose.rotation() * tau.head<3>();
    const Eigen::Vector3d moment =
        base_pose.rotation() * tau.segment<3>(3) + (base_pose.translation() - data.com[0]).cross(force);
    Vector6d wrench;
    wrench << force, moment;
    out.base_wrench_residual.push_back(wrench);
  }
  return out;
}

}  // namespace kleg
