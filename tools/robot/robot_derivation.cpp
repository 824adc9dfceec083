#include "kleg/tools/robot/robot_derivation.h"

#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kleg/core/input/error.h"

namespace kleg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kReachStep = 1e-3;        ///< [m] the bisection's resolution of the reach scale s
constexpr double kLargestReach = 10.0;     ///< [m] no leg reaches further (limits::kRobotSize)
constexpr double kDamping = 1e-6;          ///< [m²] Levenberg–Marquardt's least damping

const Eigen::Vector3d kNormal = Eigen::Vector3d::UnitZ();  // n at derivation: the ground is level

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

std::string legKey(std::size_t leg, const char* key) { return "robot.legs[" + std::to_string(leg) + "]." + key; }

/// The leg's IK solutions over the grid, or false at the first point it misses.
bool reachesGrid(LegIk& ik, const std::vector<Eigen::Vector3d>& grid, const Eigen::VectorXd& q_stand,
                 std::vector<Eigen::VectorXd>* solutions) {
  Eigen::VectorXd q = q_stand;
  if (solutions) solutions->clear();
  for (const Eigen::Vector3d& target : grid) {
    if (!ik.solve(target, q)) return false;
    if (solutions) solutions->push_back(q);
  }
  return true;
}

/// The largest f [N] such that each edge f·(±μ, ±μ, 1) of the friction
/// pyramid needs |J_λᵀ F| within every joint's effort limit, over the
/// configurations; infinite when no joint of the leg has one.
double largestNormalForce(LegIk& ik, const PinocchioRobot& robot, std::size_t leg,
                          const std::vector<Eigen::VectorXd>& configurations, double mu) {
  const LegChain& chain = robot.legs[leg];
  double most = kInf;
  for (const Eigen::VectorXd& q : configurations) {
    const Eigen::MatrixXd J = ik.contactJacobian(q);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const Eigen::VectorXd torque = J.transpose() * Eigen::Vector3d(sx * mu, sy * mu, 1.0);  // per newton
        for (std::size_t k = 0; k < chain.v_index.size(); ++k) {
          const double effort = robot.model.effortLimit[chain.v_index[k]];
          if (!(effort > 0.0) || !std::isfinite(effort) || std::abs(torque[k]) < 1e-12) continue;
          most = std::min(most, effort / std::abs(torque[k]));
        }
      }
  }
  return most;
}

}  // namespace

LegIk::LegIk(const PinocchioRobot& robot, std::size_t leg, double joint_margin)
    : robot_(robot), leg_(robot.legs[leg]), data_(robot.model), jacobian_(6, robot.model.nv) {
  const std::size_t n = leg_.joints.size();
  lower_.resize(static_cast<Eigen::Index>(n));
  upper_.resize(static_cast<Eigen::Index>(n));
  Eigen::VectorXd stand(static_cast<Eigen::Index>(n)), middle(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const int iq = leg_.q_index[k];
    lower_[k] = robot.model.lowerPositionLimit[iq] + joint_margin;
    upper_[k] = robot.model.upperPositionLimit[iq] - joint_margin;
    if (lower_[k] > upper_[k])
      throw UrdfRobotError("robot.joint_margin", "joint '" + robot.model.names[leg_.joints[k]] + "' moves over " +
                                                     quantityText(upper_[k] - lower_[k] + 2 * joint_margin, "rad") +
                                                     ", less than twice the margin");
    stand[k] = std::clamp(robot.q_stand[iq], lower_[k], upper_[k]);
    middle[k] = 0.5 * (lower_[k] + upper_[k]);
  }
  // The stand, the middle of the range and two points between them and the
  // range's ends: enough to leave a fold of a knee that the first one is stuck on.
  seeds_ = {stand, middle, lower_ + 0.25 * (upper_ - lower_), lower_ + 0.75 * (upper_ - lower_)};
}

Eigen::Vector3d LegIk::contactPoint(const Eigen::VectorXd& q) {
  pinocchio::computeFrameJacobian(robot_.model, data_, q, leg_.foot, pinocchio::LOCAL_WORLD_ALIGNED, jacobian_);
  return data_.oMf[leg_.foot].translation() - leg_.foot_radius * kNormal;
}

Eigen::MatrixXd LegIk::contactJacobian(const Eigen::VectorXd& q) {
  pinocchio::computeFrameJacobian(robot_.model, data_, q, leg_.foot, pinocchio::LOCAL_WORLD_ALIGNED, jacobian_);
  // The material point at the contact, −r·n from the frame: v = v_f + ω × (−r n).
  const Eigen::Matrix3d shift = skew(-leg_.foot_radius * kNormal);
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(leg_.v_index.size()));
  for (std::size_t k = 0; k < leg_.v_index.size(); ++k)
    J.col(k) = jacobian_.block<3, 1>(0, leg_.v_index[k]) - shift * jacobian_.block<3, 1>(3, leg_.v_index[k]);
  return J;
}

bool LegIk::descend(const Eigen::Vector3d& target, Eigen::VectorXd& q) {
  const std::size_t n = leg_.q_index.size();
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(n));
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const Eigen::Vector3d error = target - contactPoint(q);  // also fills jacobian_
    const double norm = error.norm();
    if (norm < kTolerance) return true;
    for (std::size_t k = 0; k < n; ++k) J.col(k) = jacobian_.block<3, 1>(0, leg_.v_index[k]);
    // dq = Jᵀ (J Jᵀ + λ I)⁻¹ e, λ growing with the error (Levenberg–Marquardt).
    const Eigen::Matrix3d A = J * J.transpose() + (kDamping + 1e-3 * norm * norm) * Eigen::Matrix3d::Identity();
    const Eigen::VectorXd step = J.transpose() * A.ldlt().solve(error);
    double moved = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const int iq = leg_.q_index[k];
      const double next = std::clamp(q[iq] + step[k], lower_[k], upper_[k]);
      moved = std::max(moved, std::abs(next - q[iq]));
      q[iq] = next;
    }
    if (moved < 1e-12) return false;  // stuck against the limits
  }
  return (target - contactPoint(q)).norm() < kTolerance;
}

bool LegIk::solve(const Eigen::Vector3d& target, Eigen::VectorXd& q) {
  Eigen::VectorXd trial = q;
  for (std::size_t k = 0; k < leg_.q_index.size(); ++k)
    trial[leg_.q_index[k]] = std::clamp(trial[leg_.q_index[k]], lower_[k], upper_[k]);
  if (descend(target, trial)) {
    q = trial;
    return true;
  }
  for (const Eigen::VectorXd& seed : seeds_) {
    trial = q;
    for (std::size_t k = 0; k < leg_.q_index.size(); ++k) trial[leg_.q_index[k]] = seed[k];
    if (descend(target, trial)) {
      q = trial;
      return true;
    }
  }
  return false;
}

std::vector<Eigen::Vector3d> reachGrid(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_widths) {
  std::vector<Eigen::Vector3d> grid;
  // Row by row, back and forth, so that each IK starts beside the last solution.
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        const int jj = i % 2 ? 4 - j : j, kk = (i * 5 + j) % 2 ? 4 - k : k;
        const Eigen::Vector3d u((i - 2) / 2.0, (jj - 2) / 2.0, (kk - 2) / 2.0);
        grid.push_back(centre + half_widths.cwiseProduct(u));
      }
  return grid;
}

DerivedRobot deriveFromModel(const PinocchioRobot& robot, const UrdfRobot& keys, double friction) {
  const pinocchio::Model& model = robot.model;
  pinocchio::Data data(model);
  const Eigen::VectorXd& q_s = robot.q_stand;
  DerivedRobot derived;
  derived.mass = pinocchio::computeTotalMass(model);
  derived.com = pinocchio::centerOfMass(model, data, q_s);
  pinocchio::ccrba(model, data, q_s, Eigen::VectorXd::Zero(model.nv));
  derived.inertia = data.Ig.inertia().matrix();  // about c_s; the base is the world frame here

  double mean_height = 0.0;
  std::vector<Eigen::Vector3d> contacts;
  for (std::size_t i = 0; i < robot.legs.size(); ++i) {
    LegIk ik(robot, i, keys.joint_margin);
    contacts.push_back(ik.contactPoint(q_s));
    mean_height += contacts.back().z() / static_cast<double>(robot.legs.size());
    // A foot that stands at or above the whole-body CoM carries no body: the
    // stand does not put the robot on its feet.
    if (contacts.back().z() >= derived.com.z())
      throw UrdfRobotError("robot.stand", "frame '" + keys.legs[i].frame + "' of leg " + keys.legs[i].name +
                                              " stands " + quantityText(contacts.back().z() - derived.com.z(), "m") +
                                              " above the whole-body CoM: the stand must put every foot below it");
  }
  derived.nominal_height = derived.com.z() - mean_height;

  for (std::size_t i = 0; i < robot.legs.size(); ++i) {
    const UrdfLeg& written = keys.legs[i];
    LegIk ik(robot, i, keys.joint_margin);
    DerivedLeg leg;
    leg.name = written.name;
    leg.frame = written.frame;
    leg.foot_radius = robot.legs[i].foot_radius;
    leg.nominal = contacts[i] - derived.com;
    std::vector<Eigen::VectorXd> solutions;
    if (written.range) {
      leg.range = *written.range;
      if (!reachesGrid(ik, reachGrid(contacts[i], leg.range), q_s, &solutions))
        throw UrdfRobotError(legKey(i, "range"), "leg " + leg.name + " does not reach every point of this box (IK of its joints within their limits minus robot.joint_margin)");
    } else {
      // s on a 1 mm lattice: lo reaches, hi does not, until they are one step apart.
      auto reaches = [&](long steps) {
        return reachesGrid(ik, reachGrid(contacts[i], steps * kReachStep * keys.reach_aspect), q_s, nullptr);
      };
      long lo = 0, hi = 16;
      if (!reaches(lo))
        throw UrdfRobotError(legKey(i, "range"), "leg " + leg.name + " cannot hold its own stand within its joint limits minus robot.joint_margin: its derived range is empty");
      const long most = static_cast<long>(kLargestReach / kReachStep);
      while (hi < most && reaches(hi)) lo = hi, hi = std::min(2 * hi, most);
      while (hi - lo > 1) {
        const long mid = (lo + hi) / 2;
        (reaches(mid) ? lo : hi) = mid;
      }
      leg.reach_scale = lo * kReachStep;
      // The whole-body CoM moves with the leg: the box shrinks by its largest shift.
      reachesGrid(ik, reachGrid(contacts[i], leg.reach_scale * keys.reach_aspect), q_s, &solutions);
      Eigen::Vector3d shift = Eigen::Vector3d::Zero();
      for (const Eigen::VectorXd& q : solutions)
        shift = shift.cwiseMax((pinocchio::centerOfMass(model, data, q) - derived.com).cwiseAbs());
      if (lo == 0)
        throw UrdfRobotError(legKey(i, "range"), "leg " + leg.name + " cannot move its foot " +
                                                     quantityText(kReachStep, "m") + " every way within its joints' "
                                                     "limits minus robot.joint_margin: its derived range is empty");
      leg.range = leg.reach_scale * keys.reach_aspect - shift;
      if (!(leg.range.array() > 0.0).all())
        throw UrdfRobotError(legKey(i, "range"), "the derived range of leg " + leg.name + " is empty: its reach box (s = " +
                                                     quantityText(leg.reach_scale, "m") + ") is no larger than the CoM's shift over it");
      if (!reachesGrid(ik, reachGrid(contacts[i], leg.range), q_s, &solutions))
        throw UrdfRobotError(legKey(i, "range"), "leg " + leg.name + " does not reach every point of its derived box; write robot.legs[" + std::to_string(i) + "].range");
    }
    leg.max_normal_force = written.max_normal_force ? *written.max_normal_force
                                                    : largestNormalForce(ik, robot, i, solutions, friction);
    derived.legs.push_back(leg);
  }
  return derived;
}

}  // namespace kleg
