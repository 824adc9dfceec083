#include "kleg/tools/simulate/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "kleg/core/input/error.h"
#include "kleg/tools/simulate/mujoco_robot.h"
#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation_plan.h"
#include "kleg/tools/simulate/whole_body_controller.h"

namespace kleg::simulate {

namespace {

using Vec3 = std::array<double, 3>;

Vec3 lerp(const Vec3& a, const Vec3& b, double s) {
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// The rotation angle between two unit quaternions, 2 acos |⟨a, b⟩| [rad].
double rotationBetween(const double* a, const double* b) {
  const double dot = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot));
}

}  // namespace

/// Runs plans on one model, interval by interval: the state it tracks and
/// what it measured.
struct Simulator::Impl {
  Impl(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options)
      : robot_storage_(std::make_unique<MujocoRobot>(plan, urdf_path, options)),
        plan_(&plan),
        robot_(*robot_storage_),
        m_(robot_.model),
        d_(robot_.data),
        options_(options) {
    if (options.controller == Controller::kWholeBody)
      wbc_ = std::make_unique<WholeBodyController>(plan, urdf_path, options);
    MujocoRobot& robot = robot_;
    run_.gains = jointPdGains(plan, options);
    run_.mujoco_version = mj_versionString();
    run_.foot_radius = robot.foot_radius;
    run_.dropped_meshes = robot.dropped_meshes;
    run_.collision_geoms = robot.collision_geoms;
    run_.shank_geoms = robot.shank_geoms;
    run_.fall_height_fraction = options.fall_height_fraction;
    run_.slip_limit = options.slip_limit;
    std::copy(m_->geom_solref + mjNREF * robot.floor_geom, m_->geom_solref + mjNREF * (robot.floor_geom + 1),
              run_.solref.begin());
    std::copy(m_->geom_solimp + mjNIMP * robot.floor_geom, m_->geom_solimp + mjNIMP * (robot.floor_geom + 1),
              run_.solimp.begin());
    const std::size_t legs = plan.legs.size();
    summary().slip_max.assign(legs, 0.0);
    stance_open_.assign(legs, -1);
    touchdown_.assign(legs, Vec3{});
  }

  void begin() {
    placeAtFirstKnot();
    timed([&] { settle(); });
  }

  /// Interval i of `plan` in its whole number of steps, `forces` on the base.
  void track(const SimulationPlan& plan, int i, const std::vector<ExternalPush>& forces) {
    if (summary().fell) return;
    if (&plan != plan_ && wbc_) wbc_->follow(plan);
    plan_ = &plan;
    timed([&] { trackInterval(i, forces); });
    last_interval_ = i;
  }

  SimulationRun finish() {
    if (!summary().fell && plan_ != nullptr) {
      measure(last_interval_, 1.0);
      record(plan_->com[last_interval_ + 1]);
      summary().com_error_final = last_com_error_;
      closeStances(now());
    }
    summary().simulated_seconds = static_cast<double>(summary().steps) * m_->opt.timestep;
    summary().real_time_factor =
        summary().wall_seconds > 0.0 ? summary().simulated_seconds / summary().wall_seconds : 0.0;
    summarizeQp();
    summary().slipped_stances = std::count_if(summary().stances.begin(), summary().stances.end(),
                                              [&](const StanceSlip& stance) { return stance.slip > run_.slip_limit; });
    return run_;
  }

  bool fell() const { return run_.summary.fell; }
  const std::string& fallReason() const { return run_.summary.fall_reason; }

  /// The whole robot's centroidal state as MuJoCo has it.
  CentroidalState centroidal() const {
    // After mj_step the derived quantities are those of the step's start:
    // brought to the state it ended in.
    mj_forward(m_, d_);
    mj_subtreeVel(m_, d_);
    CentroidalState state;
    const int b = robot_.base_body;
    const double mass = m_->body_subtreemass[b];
    for (int x = 0; x < 3; ++x) {
      state.com[x] = d_->subtree_com[3 * b + x];
      state.lin_mom[x] = mass * d_->subtree_linvel[3 * b + x];
      state.ang_mom[x] = d_->subtree_angmom[3 * b + x];
    }
    state.base = baseNow();
    return state;
  }

  /// Foot k's contact point: its sphere's lowest point.
  Vec3 contactPoint(int k) const {
    Vec3 p = footPosition(k);
    p[2] -= robot_.foot_radius[static_cast<std::size_t>(k)];
    return p;
  }

 private:
  SimulationSummary& summary() { return run_.summary; }

  template <typename Work>
  void timed(Work work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    summary().wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  std::array<double, 7> baseNow() const {
    return {d_->qpos[0], d_->qpos[1], d_->qpos[2], d_->qpos[4], d_->qpos[5], d_->qpos[6], d_->qpos[3]};
  }
  int steps(double seconds) const { return static_cast<int>(std::lround(seconds / m_->opt.timestep)); }
  double now() const { return d_->time - run_.summary.settle_seconds; }

  /// q_0 and the base pose of the first knot, raised so that the lowest foot
  /// sphere touches the ground under it (a foot radius of 0 is simulated as a sphere).
  void placeAtFirstKnot() {
    const std::array<double, 7>& base = plan_->base.front();
    d_->qpos[0] = base[0];
    d_->qpos[1] = base[1];
    d_->qpos[2] = base[2];
    d_->qpos[3] = base[6];  // MuJoCo's quaternions are w x y z
    d_->qpos[4] = base[3];
    d_->qpos[5] = base[4];
    d_->qpos[6] = base[5];
    for (std::size_t j = 0; j < robot_.qpos.size(); ++j) d_->qpos[robot_.qpos[j]] = plan_->q.front()[j];
    mj_forward(m_, d_);
    double lowest = INFINITY;
    for (std::size_t k = 0; k < robot_.foot_geom.size(); ++k) {
      const mjtNum* foot = d_->geom_xpos + 3 * robot_.foot_geom[k];
      lowest = std::min(lowest, foot[2] - robot_.foot_radius[k] - plan_->ground.height(foot[0]));
    }
    d_->qpos[2] -= lowest;
    mj_forward(m_, d_);
  }

  /// PD holding q_0 with τ_0 as feed-forward for options.settle seconds.
  void settle() {
    const int count = steps(options_.settle);
    summary().settle_seconds = count * m_->opt.timestep;
    const int every = std::max(1, steps(plan_->time[1] - plan_->time[0]));
    const int average_from = count - std::min(count, steps(SimulationSummary::kSupportWindow));
    double support = 0.0;
    summary().settle_base_height_min = d_->qpos[2];
    const std::vector<double> zero(plan_->joints.size(), 0.0);
    for (int s = 0; s < count && !summary().fell; ++s) {
      if ((count - s) % every == 0) record(plan_->com.front());
      if (s >= average_from) support += verticalSupport();
      control(plan_->tau.front(), plan_->q.front(), zero);
      mj_step(m_, d_);
      ++summary().steps;
      summary().settle_base_height_min = std::min(summary().settle_base_height_min, d_->qpos[2]);
      checkFall(plan_->base.front());
    }
    const double weight = plan_->mass * std::sqrt(plan_->gravity[0] * plan_->gravity[0] +
                                                 plan_->gravity[1] * plan_->gravity[1] + plan_->gravity[2] * plan_->gravity[2]);
    summary().settle_support_ratio = count > average_from ? support / (count - average_from) / weight : 0.0;
  }

  /// Interval i of the plan followed, in its whole number of steps.
  void trackInterval(int i, const std::vector<ExternalPush>& forces) {
    const SimulationPlan& plan = *plan_;
    const std::size_t nj = plan.joints.size();
    std::vector<double> q_ref(nj), v_ref(nj);
    const int n = steps(plan.time[i + 1] - plan.time[i]);
    record(plan.com[i]);
    for (int s = 0; s < n && !summary().fell; ++s) {
      const double a = static_cast<double>(s) / n;
      for (std::size_t j = 0; j < nj; ++j) {
        q_ref[j] = plan.q[i][j] + a * (plan.q[i + 1][j] - plan.q[i][j]);
        v_ref[j] = plan.dq[i][j] + a * (plan.dq[i + 1][j] - plan.dq[i][j]);
      }
      measure(i, a);
      if (!wbc_ || !wholeBodyControl(i, a)) control(plan.tau[i], q_ref, v_ref);
      pushBase(forces);
      mj_step(m_, d_);
      ++summary().steps;
      const double next = static_cast<double>(s + 1) / n;
      std::array<double, 7> planned{};
      for (int x = 0; x < 3; ++x) planned[x] = plan.base[i][x] + next * (plan.base[i + 1][x] - plan.base[i][x]);
      checkFall(planned);
    }
  }

  /// The forces acting at the middle of the coming step, on the base at
  /// the whole robot's CoM: where the planner's model applies a force, so
  /// that it turns the robot no more than the model says. They enter the
  /// free joint's generalized forces, which the controller leaves alone.
  void pushBase(const std::vector<ExternalPush>& forces) {
    mjtNum total[3] = {0.0, 0.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
    const double middle = now() + 0.5 * m_->opt.timestep;
    for (const ExternalPush& force : forces)
      if (force.actsAt(middle))
        for (int x = 0; x < 3; ++x) total[x] += force.force[x];
    for (int x = 0; x < 6; ++x) d_->qfrc_applied[x] = 0.0;
    if (total[0] == 0.0 && total[1] == 0.0 && total[2] == 0.0) return;
    mjtNum point[3];
    for (int x = 0; x < 3; ++x) point[x] = d_->subtree_com[3 * robot_.base_body + x];
    mj_applyFT(m_, d_, total, torque, point, robot_.base_body, d_->qfrc_applied);
  }

  /// The joint torques into qfrc_applied: feed-forward τ_ff, PD toward the
  /// references, each clip counted.
  void control(const std::vector<double>& tau_ff, const std::vector<double>& q_ref, const std::vector<double>& v_ref) {
    for (std::size_t j = 0; j < robot_.dof.size(); ++j) {
      bool saturated = false;
      d_->qfrc_applied[robot_.dof[j]] = jointTorque(run_.gains, tau_ff[j], q_ref[j], v_ref[j], d_->qpos[robot_.qpos[j]],
                                                    d_->qvel[robot_.dof[j]], plan_->effort[j], saturated);
      if (saturated) ++summary().saturations;
    }
  }

  /// The whole-body controller's torques into qfrc_applied, each clip at
  /// the effort limit counted (the QP bounds them: a clip is its tolerance
  /// or a fallback's); false when the QP failed.
  bool wholeBodyControl(int i, double a) {
    RobotState state;
    for (int x = 0; x < 3; ++x) {
      state.base[x] = d_->qpos[x];
      state.linear[x] = d_->qvel[x];
      state.angular[x] = d_->qvel[3 + x];
    }
    state.base[3] = d_->qpos[4];
    state.base[4] = d_->qpos[5];
    state.base[5] = d_->qpos[6];
    state.base[6] = d_->qpos[3];
    for (std::size_t j = 0; j < robot_.qpos.size(); ++j) {
      state.q.push_back(d_->qpos[robot_.qpos[j]]);
      state.dq.push_back(d_->qvel[robot_.dof[j]]);
    }
    const WholeBodyStep step = wbc_->control(state, i, a, tau_);
    ++run_.qp.solves;
    solve_seconds_.push_back(step.solve_seconds);
    if (!step.solved) {
      ++run_.qp.failures;
      return false;
    }
    for (std::size_t j = 0; j < robot_.dof.size(); ++j) {
      const double effort = plan_->effort[j];
      double tau = tau_[j];
      if (effort > 0.0 && std::fabs(tau) > effort * (1.0 + kEffortTolerance)) ++summary().saturations;
      if (effort > 0.0) tau = std::clamp(tau, -effort, effort);
      d_->qfrc_applied[robot_.dof[j]] = tau;
    }
    return true;
  }

  void summarizeQp() {
    if (solve_seconds_.empty()) return;
    std::vector<double> sorted = solve_seconds_;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    run_.qp.median_seconds = sorted[sorted.size() / 2];
    run_.qp.max_seconds = *std::max_element(solve_seconds_.begin(), solve_seconds_.end());
  }

  /// The ground's force on foot k in the world frame, summed over its contacts [N].
  Vec3 footForce(int k) const {
    Vec3 total{0.0, 0.0, 0.0};
    for (int c = 0; c < d_->ncon; ++c) {
      const mjContact& contact = d_->contact[c];
      if (contact.geom[0] != robot_.foot_geom[k] && contact.geom[1] != robot_.foot_geom[k]) continue;
      mjtNum local[6];
      mj_contactForce(m_, d_, c, local);
      // The force on geom[1] from geom[0], in the contact frame (rows: normal, tangents).
      const double sign = contact.geom[1] == robot_.foot_geom[k] ? 1.0 : -1.0;
      for (int r = 0; r < 3; ++r)
        for (int x = 0; x < 3; ++x) total[x] += sign * contact.frame[3 * r + x] * local[r];
    }
    return total;
  }

  double verticalSupport() const {
    double total = 0.0;
    for (std::size_t k = 0; k < robot_.foot_geom.size(); ++k) total += footForce(static_cast<int>(k))[2];
    return total;
  }

  Vec3 footPosition(int k) const {
    const mjtNum* p = d_->geom_xpos + 3 * robot_.foot_geom[k];
    return {p[0], p[1], p[2]};
  }

  bool footOnGround(int k) const {
    for (int c = 0; c < d_->ncon; ++c)
      if (d_->contact[c].geom[0] == robot_.foot_geom[k] || d_->contact[c].geom[1] == robot_.foot_geom[k]) return true;
    return false;
  }

  Vec3 com() const {
    const mjtNum* c = d_->subtree_com + 3 * robot_.base_body;
    return {c[0], c[1], c[2]};
  }

  /// Errors against the plan at fraction `a` of interval i, and each
  /// stance's slip: from where MuJoCo first sees the foot on the ground.
  void measure(int i, double a) {
    last_com_error_ = distance(com(), lerp(plan_->com[i], plan_->com[i + 1], a));
    summary().com_error_max = std::max(summary().com_error_max, last_com_error_);
    double planned[4];
    plannedOrientation(i, a, planned);
    summary().orientation_error_max = std::max(summary().orientation_error_max, rotationBetween(d_->qpos + 3, planned));
    const double t = now();
    for (std::size_t k = 0; k < plan_->legs.size(); ++k) {
      const int leg = static_cast<int>(k);
      const bool stance = plan_->contact[std::min(i, plan_->intervals() - 1)][k];
      if (stance != footOnGround(leg)) ++summary().contact_mismatches;
      if (!stance) {
        closeStance(leg, t);
        continue;
      }
      if (stance_open_[k] < 0) {
        stance_open_[k] = static_cast<int>(summary().stances.size());
        summary().stances.push_back({leg, t, t, 0.0, false});
      }
      StanceSlip& open = summary().stances[stance_open_[k]];
      open.end = t;
      const Vec3 foot = footPosition(leg);
      if (!open.touched && footOnGround(leg)) {
        open.touched = true;
        touchdown_[k] = foot;
      }
      if (open.touched) {
        const double slip = std::hypot(foot[0] - touchdown_[k][0], foot[1] - touchdown_[k][1]);
        open.slip = std::max(open.slip, slip);
        summary().slip_max[k] = std::max(summary().slip_max[k], slip);
      }
    }
  }

  /// The plan's base quaternion at fraction `a` of interval i, w x y z:
  /// the knots' normalized linear blend (the shorter way round).
  void plannedOrientation(int i, double a, double* wxyz) const {
    const std::array<double, 7>& p = plan_->base[i];
    const std::array<double, 7>& q = plan_->base[i + 1];
    const double sign = p[3] * q[3] + p[4] * q[4] + p[5] * q[5] + p[6] * q[6] < 0.0 ? -1.0 : 1.0;
    const int order[4] = {6, 3, 4, 5};
    double norm = 0.0;
    for (int c = 0; c < 4; ++c) {
      wxyz[c] = (1.0 - a) * p[order[c]] + a * sign * q[order[c]];
      norm += wxyz[c] * wxyz[c];
    }
    for (int c = 0; c < 4; ++c) wxyz[c] /= std::sqrt(norm);
  }

  void closeStance(int leg, double t) {
    if (stance_open_[leg] < 0) return;
    summary().stances[stance_open_[leg]].end = t;
    stance_open_[leg] = -1;
  }

  void closeStances(double t) {
    for (std::size_t k = 0; k < stance_open_.size(); ++k) closeStance(static_cast<int>(k), t);
  }

  /// The current slip of leg k's open stance, 0 when it is in the air.
  double currentSlip(int k) const {
    if (stance_open_[k] < 0 || !run_.summary.stances[stance_open_[k]].touched) return 0.0;
    const Vec3 foot = footPosition(k);
    return std::hypot(foot[0] - touchdown_[k][0], foot[1] - touchdown_[k][1]);
  }

  void record(const Vec3& planned_com) {
    SimulationSample sample;
    sample.time = now();
    for (int x = 0; x < 3; ++x) sample.base[x] = d_->qpos[x];
    sample.base[3] = d_->qpos[4];
    sample.base[4] = d_->qpos[5];
    sample.base[5] = d_->qpos[6];
    sample.base[6] = d_->qpos[3];
    sample.com = com();
    sample.planned_com = planned_com;
    for (int address : robot_.qpos) sample.q.push_back(d_->qpos[address]);
    for (std::size_t k = 0; k < plan_->legs.size(); ++k) {
      sample.force.push_back(footForce(static_cast<int>(k)));
      sample.slip.push_back(currentSlip(static_cast<int>(k)));
    }
    run_.samples.push_back(std::move(sample));
  }

  /// A fall: the base's height above the ground under it below its fraction
  /// of the planned base's (`planned`, position), or a geom other than a
  /// foot sphere touching the ground.
  void checkFall(const std::array<double, 7>& planned) {
    const LevelPieces& ground = plan_->ground;
    const double limit = options_.fall_height_fraction * (planned[2] - ground.height(planned[0]));
    const double height = d_->qpos[2] - ground.height(d_->qpos[0]);
    if (height < limit) {
      fall("base " + quantityText(height, "m") + " above the ground, below " + quantityText(limit, "m"));
      return;
    }
    for (int c = 0; c < d_->ncon; ++c) {
      const mjContact& contact = d_->contact[c];
      const int other = robot_.isGround(contact.geom[0]) ? contact.geom[1] : contact.geom[0];
      if (std::find(robot_.foot_geom.begin(), robot_.foot_geom.end(), other) != robot_.foot_geom.end()) continue;
      const char* body = mj_id2name(m_, mjOBJ_BODY, m_->geom_bodyid[other]);
      fall(std::string(body ? body : "a body") + " touches the ground");
      return;
    }
  }

  void fall(const std::string& reason) {
    summary().fell = true;
    summary().fall_time = now();
    summary().fall_reason = reason;
    summary().com_error_final = last_com_error_;
    closeStances(now());
  }

  std::unique_ptr<MujocoRobot> robot_storage_;
  const SimulationPlan* plan_;   ///< the plan followed now
  MujocoRobot& robot_;
  mjModel* m_;
  mjData* d_;
  const SimulateOptions& options_;
  std::unique_ptr<WholeBodyController> wbc_;  ///< none: joint PD tracks the plan
  int last_interval_ = -1;
  std::vector<double> tau_;   ///< the controller's last torques
  std::vector<double> solve_seconds_;
  static constexpr double kEffortTolerance = 1e-6;  ///< relative: the QP's own tolerance on its bounds
  SimulationRun run_;
  std::vector<int> stance_open_;  ///< [K] index in summary.stances of the leg's open stance, −1 in the air
  std::vector<Vec3> touchdown_;   ///< [K] where the open stance's foot touched down
  double last_com_error_ = 0.0;
};

Simulator::Simulator(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options)
    : impl_(std::make_unique<Impl>(plan, urdf_path, options)) {}

Simulator::~Simulator() = default;

void Simulator::begin() { impl_->begin(); }

void Simulator::track(const SimulationPlan& plan, int interval, const std::vector<ExternalPush>& forces) {
  impl_->track(plan, interval, forces);
}

SimulationRun Simulator::finish() { return impl_->finish(); }

bool Simulator::fell() const { return impl_->fell(); }

const std::string& Simulator::fallReason() const { return impl_->fallReason(); }

CentroidalState Simulator::centroidal() const { return impl_->centroidal(); }

std::array<double, 3> Simulator::contactPoint(int leg) const { return impl_->contactPoint(leg); }

SimulationRun simulatePlan(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options) {
  Simulator simulator(plan, urdf_path, options);
  simulator.begin();
  for (int i = 0; i < plan.intervals() && !simulator.fell(); ++i) simulator.track(plan, i, {});
  return simulator.finish();
}

}  // namespace kleg::simulate
