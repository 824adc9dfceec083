#include "kleg/core/output/solution_writer.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <initializer_list>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "kleg/core/output/csv_field.h"
#include "kleg/core/output/json_writer.h"
#include "kleg/core/output/layout_text.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/core/output/warm_start.h"
#include "kleg/core/terrain/level_pieces.h"
#include "kleg/core/terrain/stones_terrain.h"

namespace kleg {
namespace {

using nlohmann::json;

constexpr int kTerrainSamplesX = 80;       ///< grid of the terrain picture
constexpr int kTerrainSamplesY = 50;
constexpr double kTerrainMargin = 0.5;     ///< [m] around path and footholds

void vec(JsonWriter& w, const Eigen::Vector3d& v) { w.numbers(v.data(), 3); }

void vecs(JsonWriter& w, const std::vector<Eigen::Vector3d>& list) {
  w.beginArray();
  for (const auto& v : list) vec(w, v);
  w.endArray();
}

/// Members of an object, each a list of vectors.
void vecMembers(JsonWriter& w,
                std::initializer_list<std::pair<const char*, const std::vector<Eigen::Vector3d>*>> members) {
  for (const auto& [name, list] : members) {
    w.key(name);
    vecs(w, *list);
  }
}

void strings(JsonWriter& w, const std::vector<std::string>& list) {
  w.beginArray();
  for (const auto& text : list) w.value(text);
  w.endArray();
}

/// `robot`: what a URDF robot's derivation gave (docs/robots.md); null for a
/// robot written by hand.
void robotJson(JsonWriter& w, const Scenario& s) {
  if (!s.derived_robot || !s.urdf_robot) {
    w.null();
    return;
  }
  const DerivedRobot& d = *s.derived_robot;
  w.beginObject().key("mass").value(d.mass).key("inertia").beginArray();
  for (int r = 0; r < 3; ++r) vec(w, d.inertia.row(r).transpose());
  w.endArray().key("com");
  vec(w, d.com);
  w.key("nominal_height").value(d.nominal_height).key("legs").beginArray();
  for (const DerivedLeg& leg : d.legs) {
    w.beginObject().key("name").value(leg.name).key("frame").value(leg.frame).key("nominal");
    vec(w, leg.nominal);
    w.key("range");
    vec(w, leg.range);
    w.key("max_normal_force").value(leg.max_normal_force).key("foot_radius").value(leg.foot_radius).endObject();
  }
  w.endArray().key("urdf").value(d.urdf_path).key("sha256").value(d.urdf_sha256).endObject();
}

void polygon(JsonWriter& w, const std::vector<Eigen::Vector2d>& vertices) {
  w.beginArray();
  for (const auto& v : vertices) w.numbers(v.data(), 2);
  w.endArray();
}

void terrainJson(JsonWriter& w, const PlanningProblem& pp, const Plan& plan) {
  const Environment& env = pp.scenario->environment;
  const Terrain& terrain = *env.terrain;
  Eigen::Vector2d lo(plan.com.front().x(), plan.com.front().y()), hi = lo;
  const auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  };
  for (const auto& c : plan.com) grow(c);
  for (const auto& f : plan.footholds) grow(f.position), grow(f.desired);
  for (const NoGoRegion& region : env.no_go) {
    lo = lo.cwiseMin(region.lowerCorner());
    hi = hi.cwiseMax(region.upperCorner());
  }
  lo.array() -= kTerrainMargin;
  hi.array() += kTerrainMargin;

  std::vector<double> xs, ys;
  for (int c = 0; c < kTerrainSamplesX; ++c) xs.push_back(lo.x() + (hi.x() - lo.x()) * c / (kTerrainSamplesX - 1));
  for (int r = 0; r < kTerrainSamplesY; ++r) ys.push_back(lo.y() + (hi.y() - lo.y()) * r / (kTerrainSamplesY - 1));
  w.beginObject().key("type").value(terrain.type()).key("samples").beginObject();
  w.key("x").numbers(xs).key("y").numbers(ys).key("height").beginArray();
  for (const double y : ys) {
    w.beginArray();
    for (const double x : xs) w.value(terrain.height(x, y));
    w.endArray();
  }
  w.endArray().key("foothold_allowed").beginArray();
  for (const double y : ys) {
    w.beginArray();
    for (const double x : xs) w.value(terrain.footholdAllowed(x, y));
    w.endArray();
  }
  w.endArray().endObject();
  // Stepping stones are drawn as they are; their gaps are the ground between.
  const auto* stepping = dynamic_cast<const StonesTerrain*>(&terrain);
  if (stepping != nullptr) {
    w.key("stones").beginArray();
    for (const Stone& stone : stepping->stones()) {
      w.beginObject().key("height").value(stone.height);
      if (stone.shape == Stone::Shape::circle) {
        const double circle[] = {stone.center.x(), stone.center.y(), stone.radius};
        w.key("circle").numbers(circle, 3);
      } else {
        w.key("polygon");
        polygon(w, stone.vertices);
      }
      w.endObject();
    }
    w.endArray();
  }
  // Stretches in x along the path's mean y where no foot may stand (gaps).
  w.key("gaps").beginArray();
  const double y_mid = 0.5 * (lo.y() + hi.y());
  constexpr int kGapScan = 2000;
  bool open = false;
  double gap_start = 0.0;
  for (int k = 0; k <= kGapScan && stepping == nullptr; ++k) {
    const double x = lo.x() + (hi.x() - lo.x()) * k / kGapScan;
    const bool blocked = !terrain.footholdAllowed(x, y_mid);
    if (blocked && !open) open = true, gap_start = x;
    if (!blocked && open) {
      open = false;
      const double gap[] = {gap_start, x};
      w.numbers(gap, 2);
    }
  }
  if (open) {
    const double gap[] = {gap_start, hi.x()};
    w.numbers(gap, 2);
  }
  w.endArray().key("no_go").beginArray();
  for (const NoGoRegion& region : env.no_go) {
    w.beginObject();
    if (region.shape() == NoGoRegion::Shape::circle) {
      const double circle[] = {region.center().x(), region.center().y(), region.radius()};
      w.key("circle").numbers(circle, 3);
    } else {
      w.key("polygon");
      polygon(w, region.vertices());
    }
    w.endObject();
  }
  w.endArray();
  // Level pieces between edges across x, exactly, for a simulator's ground.
  if (const std::optional<LevelPieces> pieces = levelPiecesOf(terrain)) {
    w.key("levels").beginObject().key("edges").numbers(pieces->edges);
    w.key("heights").numbers(pieces->heights).endObject();
  }
  w.endObject();
}

/// `swing`: each leg's foot at each knot where it is in the air, null where it is in contact.
void swingJson(JsonWriter& w, const Plan& plan) {
  w.beginArray();
  for (const auto& feet : swingFeet(plan)) {
    w.beginArray();
    for (const auto& foot : feet)
      if (foot) vec(w, *foot);
      else w.null();
    w.endArray();
  }
  w.endArray();
}

/// An index, or null where there is none (−1).
void indexOrNull(JsonWriter& w, int index) {
  if (index >= 0) w.value(index);
  else w.null();
}

/// A leg's name, or null for −1.
void legOrNull(JsonWriter& w, const std::vector<std::string>& names, int leg) {
  if (leg >= 0) w.value(names[static_cast<std::size_t>(leg)]);
  else w.null();
}

std::vector<std::string> legNames(const Scenario& s) {
  std::vector<std::string> names;
  for (const Leg& leg : s.robot.legs) names.push_back(leg.name);
  return names;
}

/// The worst violated rows, as docs/outputs.md lists them under `violations`.
void violationsJson(JsonWriter& w, const PlanningProblem& pp, const ViolationReport& report) {
  const std::vector<std::string> legs = legNames(*pp.scenario);
  w.beginArray();
  for (const Violation& v : report.worst) {
    w.beginObject().key("block").value(v.block).key("phase");
    indexOrNull(w, v.phase);
    w.key("leg");
    legOrNull(w, legs, v.leg);
    w.key("time").value(v.time).key("violation").value(v.violation).key("unit").value(v.unit).key("row");
    indexOrNull(w, v.row);
    w.key("what").value(v.what).endObject();
  }
  w.endArray();
}

/// The findings of the elastic problem, as docs/outputs.md lists them under `diagnosis`.
void diagnosisJson(JsonWriter& w, const PlanningProblem& pp, const Diagnosis& d) {
  const std::vector<std::string> names = legNames(*pp.scenario);
  w.beginArray();
  for (const DiagnosisFinding& f : d.findings) {
    w.beginObject().key("family").value(f.family).key("legs").beginArray();
    for (int leg : f.legs) w.value(names[static_cast<std::size_t>(leg)]);
    w.endArray().key("t_start").value(f.t_start).key("t_end").value(f.t_end).key("slack").value(f.slack);
    w.key("unit").value(f.unit).key("parameter");
    if (f.parameter.empty()) w.null();
    else w.value(f.parameter);
    w.key("needed").value(f.needed).key("text").value(f.text).endObject();
  }
  w.endArray();
}

void rows(JsonWriter& w, const std::vector<Eigen::VectorXd>& list) {
  w.beginArray();
  for (const auto& v : list) w.numbers(v.data(), static_cast<std::size_t>(v.size()));
  w.endArray();
}

template <int Size>
void fixedRows(JsonWriter& w, const std::vector<Eigen::Matrix<double, Size, 1>>& list) {
  w.beginArray();
  for (const auto& v : list) w.numbers(v.data(), Size);
  w.endArray();
}

void limitCheckJson(JsonWriter& w, const JointSpacePlan& joints, const JointLimitCheck& check) {
  if (check.joint < 0) {
    w.null();
    return;
  }
  w.beginObject().key("joint").value(joints.names[static_cast<std::size_t>(check.joint)]).key("leg");
  legOrNull(w, joints.legs, joints.leg[static_cast<std::size_t>(check.joint)]);
  w.key("time").value(joints.time[static_cast<std::size_t>(check.knot)]).key("value").value(check.value);
  w.key("limit").value(check.limit).key("exceeded").value(check.exceeded).endObject();
}

/// The `joints` block (docs/outputs.md): the plan in joint space and its checks.
void jointsJson(JsonWriter& w, const JointSpacePlan& joints) {
  const JointSpaceChecks checks = checkJointSpace(joints);
  w.beginObject().key("names");
  strings(w, joints.names);
  w.key("leg").beginArray();
  for (int l : joints.leg) legOrNull(w, joints.legs, l);
  w.endArray();
  const std::pair<const char*, const std::vector<Eigen::VectorXd>*> per_knot[] = {
      {"q", &joints.q}, {"dq", &joints.dq}, {"ddq", &joints.ddq}, {"tau", &joints.tau}};
  for (const auto& [name, list] : per_knot) {
    w.key(name);
    rows(w, *list);
  }
  w.key("base");
  fixedRows(w, joints.base);
  w.key("lower").numbers(joints.lower.data(), static_cast<std::size_t>(joints.lower.size()));
  w.key("upper").numbers(joints.upper.data(), static_cast<std::size_t>(joints.upper.size()));
  w.key("velocity").numbers(joints.velocity.data(), static_cast<std::size_t>(joints.velocity.size()));
  w.key("effort").numbers(joints.effort.data(), static_cast<std::size_t>(joints.effort.size()));
  w.key("ik_tolerance").value(joints.ik_tolerance).key("ik_residual").numbers(joints.ik_residual);
  w.key("ik_leg_residual").beginArray();
  for (const auto& residuals : joints.ik_leg_residual) w.numbers(residuals);
  w.endArray();
  w.key("base_wrench_residual");
  fixedRows(w, joints.base_wrench_residual);
  w.key("momentum_mismatch").numbers(joints.momentum_mismatch);
  w.key("checks").beginObject().key("position");
  limitCheckJson(w, joints, checks.position);
  w.key("velocity");
  limitCheckJson(w, joints, checks.velocity);
  w.key("torque");
  limitCheckJson(w, joints, checks.torque);
  w.key("ik_residual").value(checks.ik_residual).key("base_force").value(checks.base_force);
  w.key("base_moment").value(checks.base_moment).key("momentum_mismatch").value(checks.momentum_mismatch);
  w.key("warnings");
  strings(w, jointSpaceWarnings(joints, checks));
  w.endObject().endObject();
}

std::string solutionText(const PlanningProblem& pp, const Plan& plan, const SolverResult& result, double setup_seconds,
                         const PlanReadings& readings, const SolverResult* warm_start, const JointSpacePlan* joints,
                         const Diagnosis* diagnosis) {
  const Scenario& s = *pp.scenario;
  JsonWriter w;
  w.beginObject();
  w.key("scenario").value(s.name).key("model").value(modelName(s.model)).key("solver").value(result.solver);
  w.key("status").value(statusName(result.status)).key("converged").value(result.converged());
  w.key("message").value(result.message).key("iterations").value(result.iterations);
  w.key("solve_seconds").value(result.seconds).key("setup_seconds").value(setup_seconds);
  w.key("objective").value(result.objective).key("objective_terms").beginObject();
  for (const auto& [name, term] : plan.objective_terms) w.key(name).value(term);
  w.endObject().key("max_violation").value(result.max_violation).key("violations");
  violationsJson(w, pp, readings.violations);
  w.key("diagnosis");
  if (diagnosis) diagnosisJson(w, pp, *diagnosis);
  else w.null();
  w.key("diagnosis_solve");
  if (diagnosis)
    w.beginObject().key("solver").value(diagnosis->solver).key("status").value(statusName(diagnosis->status))
        .key("iterations").value(diagnosis->iterations).key("seconds").value(diagnosis->seconds).endObject();
  else
    w.null();
  if (warm_start)
    w.key("warm_start").beginObject().key("model").value(modelName(warmStartModel(s)))
        .key("swing").value(warmStartSwing(s))
        .key("status").value(statusName(warm_start->status)).key("iterations").value(warm_start->iterations)
        .key("seconds").value(warm_start->seconds).key("objective").value(warm_start->objective).endObject();
  w.key("resimulation_error").value(readings.resimulation_error).key("dt").value(pp.layout.dt);
  w.key("mass").value(s.robot.mass).key("gravity");
  vec(w, s.environment.gravityVector());
  w.key("friction").value(s.environment.friction).key("max_normal_force");
  if (s.robot.hasMaxNormalForce()) w.value(s.robot.max_normal_force);
  else w.null();
  w.key("legs");
  strings(w, legNames(s));
  // The reach boxes, for figures and programs that check a foot against them.
  w.key("reach").beginArray();
  for (const Leg& leg : s.robot.legs) {
    w.beginObject().key("nominal");
    vec(w, leg.nominal);
    w.key("range");
    vec(w, leg.range);
    w.endObject();
  }
  w.endArray();
  if (s.derived_robot) {
    w.key("robot");
    robotJson(w, s);
  }
  w.key("time").numbers(plan.time);
  if (!plan.durations.empty())
    w.key("durations").numbers(plan.durations).key("written_durations").numbers(plan.written_durations);
  vecMembers(w, {{"com", &plan.com}, {"lin_mom", &plan.lin_mom}, {"ang_mom", &plan.ang_mom}});
  if (!plan.orientation.empty()) {
    w.key("orientation");
    vecs(w, plan.orientation);
  }
  w.key("contact").beginArray();
  for (const auto& contacts : plan.contact) {
    w.beginArray();
    for (bool b : contacts) w.value(b);
    w.endArray();
  }
  w.endArray().key("force").beginArray();
  for (std::size_t i = 0; i < plan.contact.size(); ++i) vecs(w, plan.force[i]);
  w.endArray().key("foot").beginArray();
  for (std::size_t i = 0; i < plan.contact.size(); ++i) vecs(w, plan.foot[i]);
  w.endArray().key("swing");
  swingJson(w, plan);
  w.key("footholds").beginArray();
  for (const PlannedFoothold& f : plan.footholds) {
    w.beginObject().key("leg").value(f.leg).key("first_interval").value(f.first_interval);
    w.key("last_interval").value(f.last_interval).key("position");
    vec(w, f.position);
    w.key("desired");
    vec(w, f.desired);
    w.endObject();
  }
  w.endArray().key("external_force");
  vecs(w, plan.external_force);
  w.key("reference").beginObject();
  const KnotReference& reference = pp.reference;
  vecMembers(w, {{"com", &reference.com}, {"lin_mom", &reference.lin_mom}, {"ang_mom", &reference.ang_mom}});
  w.key("yaw").numbers(reference.yaw).endObject();
  w.key("problem").beginObject().key("variables").value(pp.problem.variableCount());
  w.key("constraints").value(pp.problem.constraintCount());
  w.key("jacobian_nonzeros").value(pp.problem.jacobianPattern().nonZeros());
  w.key("hessian_nonzeros").value(pp.problem.hessianPattern().nonZeros()).endObject();
  w.key("terrain");
  terrainJson(w, pp, plan);
  if (joints) {
    w.key("joints");
    jointsJson(w, *joints);
  }
  w.endObject();
  return w.finish();
}

}  // namespace

std::string solutionJson(const PlanningProblem& pp, const Plan& plan, const SolverResult& result, double setup_seconds,
                         const SolverResult* warm_start, const JointSpacePlan* joints, const Diagnosis* diagnosis) {
  const PlanReadings readings{reportViolations(pp, result.x), resimulationError(pp, plan)};
  return solutionText(pp, plan, result, setup_seconds, readings, warm_start, joints, diagnosis);
}

std::string trajectoryCsv(const PlanningProblem& pp, const Plan& plan) {
  const Scenario& s = *pp.scenario;
  const std::size_t N = plan.contact.size(), K = s.robot.legs.size();
  std::string out;
  const bool turning = !plan.orientation.empty();
  out += "t [s],com_x [m],com_y [m],com_z [m],lin_mom_x [kg m/s],lin_mom_y [kg m/s],lin_mom_z [kg m/s],"
         "ang_mom_x [kg m^2/s],ang_mom_y [kg m^2/s],ang_mom_z [kg m^2/s]";
  if (turning) out += ",roll [rad],pitch [rad],yaw [rad]";
  // Optimized durations: the step of the interval that starts at the knot.
  const bool timed = !plan.durations.empty();
  if (timed) out += ",step [s]";
  for (const Leg& leg : s.robot.legs)
    for (const char* what : {"contact", "force_x [N]", "force_y [N]", "force_z [N]", "foot_x [m]", "foot_y [m]",
                             "foot_z [m]"})
      out += "," + csvField(leg.name + "_" + what);
  out += "\n";
  // A value that does not exist is written as nan, so that every row has
  // every column: the force of a leg off the ground, and at knot N (which
  // starts no interval) the contact and forces.
  const auto field = [&out](double v) {
    out += ',';
    appendCsvNumber(out, v);
  };
  const auto vector = [&field](const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a) field(v[a]);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.reserve(out.size() * (plan.time.size() + 1) * 2);
  for (std::size_t i = 0; i < plan.time.size(); ++i) {
    appendCsvNumber(out, plan.time[i]);
    for (const auto* v : {&plan.com[i], &plan.lin_mom[i], &plan.ang_mom[i]}) vector(*v);
    if (turning) vector(plan.orientation[i]);
    if (timed) field(i < N ? plan.step[i] : nan);
    for (std::size_t leg = 0; leg < K; ++leg) {
      const bool interval = i < N;
      const bool on = interval && plan.contact[i][leg];
      field(interval ? (on ? 1.0 : 0.0) : nan);
      vector(on ? plan.force[i][leg] : Eigen::Vector3d::Constant(nan));
      vector(footAtKnot(plan, i, leg));
    }
    out += "\n";
  }
  return out;
}

std::string jointsCsv(const JointSpacePlan& joints) {
  std::ostringstream out;
  out.precision(10);
  const auto unit = [&](std::size_t j, const char* angular, const char* linear) {
    return std::string(" [") + (joints.prismatic[j] ? linear : angular) + "]";
  };
  out << "t [s],base_x [m],base_y [m],base_z [m],base_qx,base_qy,base_qz,base_qw";
  for (std::size_t j = 0; j < joints.names.size(); ++j) {
    const std::string& name = joints.names[j];
    out << "," << csvField(name + "_q" + unit(j, "rad", "m")) << "," << csvField(name + "_dq" + unit(j, "rad/s", "m/s"))
        << "," << csvField(name + "_ddq" + unit(j, "rad/s^2", "m/s^2")) << ","
        << csvField(name + "_tau" + unit(j, "N m", "N"));
  }
  out << ",ik_residual [m],base_force_x [N],base_force_y [N],base_force_z [N],base_moment_x [N m],"
         "base_moment_y [N m],base_moment_z [N m],momentum_mismatch\n";
  // τ and the base wrench are per interval: nan at knot N.
  const auto number = [](std::ostream& to, double v) { std::isnan(v) ? to << "nan" : to << v; };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t N = joints.tau.size();
  for (std::size_t i = 0; i < joints.q.size(); ++i) {
    out << joints.time[i];
    for (int k = 0; k < 7; ++k) out << "," << joints.base[i][k];
    for (std::size_t j = 0; j < joints.names.size(); ++j) {
      const Eigen::Index c = static_cast<Eigen::Index>(j);
      out << "," << joints.q[i][c] << "," << joints.dq[i][c] << "," << joints.ddq[i][c];
      number(out << ",", i < N ? joints.tau[i][c] : nan);
    }
    out << "," << joints.ik_residual[i];
    for (int k = 0; k < 6; ++k) number(out << ",", i < N ? joints.base_wrench_residual[i][k] : nan);
    out << "," << joints.momentum_mismatch[i] << "\n";
  }
  return out.str();
}

namespace {

std::string summaryOf(const PlanningProblem& pp, const Plan& plan, const SolverResult& result, double setup_seconds,
                      const PlanReadings& readings, const SolverResult* warm_start, const JointSpacePlan* joints,
                      const Diagnosis* diagnosis) {
  const Scenario& s = *pp.scenario;
  std::ostringstream out;
  char line[256];
  out << "kleg plan: " << s.name << " (" << s.file << "), model " << modelName(s.model) << "\n";
  std::snprintf(line, sizeof line, "robot: %d legs, %.3g kg; horizon %.3g s, dt %.4g s, %d intervals, %zu phases\n",
                s.robot.legCount(), s.robot.mass, pp.layout.interval_count * pp.layout.dt, pp.layout.dt,
                pp.layout.interval_count, s.gait.phases.size());
  out << line;
  out << "phases:\n" << phaseLines(pp, "  ");
  if (!plan.durations.empty()) {
    out << "optimized durations (written → optimized, from t):\n";
    for (std::size_t p = 0; p < plan.durations.size(); ++p) {
      const PhaseSpan& span = pp.layout.spans[p];
      std::snprintf(line, sizeof line, "  %3d  %-8s %.3f s → %.3f s  (%+.0f%%), from %.3f s\n", span.index,
                    s.gait.phases[static_cast<std::size_t>(span.index)]->type().c_str(), plan.written_durations[p],
                    plan.durations[p], 100.0 * (plan.durations[p] / plan.written_durations[p] - 1.0),
                    plan.time[static_cast<std::size_t>(span.first_interval)]);
      out << line;
    }
  }
  if (pp.terrain_pass) out << terrainPassLine(*pp.terrain_pass) << "\n";
  std::snprintf(line, sizeof line, "problem: %d variables, %d constraints, %d Jacobian and %d Hessian nonzeros\n",
                pp.problem.variableCount(), pp.problem.constraintCount(), pp.problem.jacobianPattern().nonZeros(),
                pp.problem.hessianPattern().nonZeros());
  out << line;
  std::snprintf(line, sizeof line, "solver: %s, status %s%s, %d iterations, %.3f s (setup %.3f s)\n",
                result.solver.c_str(), statusName(result.status), result.converged() ? "" : " (NOT CONVERGED)",
                result.iterations, result.seconds, setup_seconds);
  out << line;
  if (warm_start) {
    std::snprintf(line, sizeof line, "warm start: %s, %s swings, status %s, %d iterations, %.3f s, objective %.10g\n",
                  modelName(warmStartModel(s)), warmStartSwing(s), statusName(warm_start->status),
                  warm_start->iterations, warm_start->seconds, warm_start->objective);
    out << line;
  }
  std::istringstream report(result.fullReport());
  out << "solve report:\n";
  for (std::string field; std::getline(report, field);) out << "  " << field << "\n";
  std::snprintf(line, sizeof line, "objective %.10g = lin_mom %.6g + ang_mom %.6g + force %.6g + foothold %.6g\n",
                result.objective, plan.objective_terms.at("lin_mom"), plan.objective_terms.at("ang_mom"),
                plan.objective_terms.at("force"), plan.objective_terms.at("foothold"));
  out << line;
  for (const char* name : {"orientation", "swing"})
    if (const auto term = plan.objective_terms.find(name); term != plan.objective_terms.end()) {
      std::snprintf(line, sizeof line, "  + %s %.6g\n", name, term->second);
      out << line;
    }
  std::snprintf(line, sizeof line, "max constraint violation %.3e, re-simulated dynamics error %.3e\n",
                result.max_violation, readings.resimulation_error);
  out << line;
  out << violationText(pp, readings.violations);
  if (diagnosis) out << diagnosisText(*diagnosis);
  if (const SwingExcursion arcs = worstSwingExcursion(pp, plan); arcs.leg >= 0) {
    std::snprintf(line, sizeof line, "drawn swing arcs: leave their reach boxes by up to %.3f m (%s, t = %.3f s)\n",
                  arcs.distance, s.robot.legs[static_cast<std::size_t>(arcs.leg)].name.c_str(), arcs.time);
    out << line;
  }
  out << swingCheckLine(pp, checkSwings(pp, plan));
  out << "footholds:\n";
  for (const PlannedFoothold& f : plan.footholds) {
    std::snprintf(line, sizeof line,
                  "  %-4s %s, %s, intervals [%d, %d): at (%.3f, %.3f, %.3f), desired (%.3f, %.3f, %.3f)\n",
                  s.robot.legs[static_cast<std::size_t>(f.leg)].name.c_str(),
                  phaseSpan(phaseAt(pp.layout, f.first_interval), phaseAt(pp.layout, f.last_interval)).c_str(),
                  timeSpan(pp.layout, f.first_interval, f.last_interval + 1).c_str(), f.first_interval,
                  f.last_interval + 1, f.position.x(), f.position.y(), f.position.z(), f.desired.x(), f.desired.y(),
                  f.desired.z());
    out << line;
  }
  if (joints) out << jointSpaceSummary(*joints, checkJointSpace(*joints));
  return out.str();
}

}  // namespace

std::string summaryText(const PlanningProblem& pp, const Plan& plan, const SolverResult& result, double setup_seconds,
                        double resimulation_error, const SolverResult* warm_start, const JointSpacePlan* joints,
                        const Diagnosis* diagnosis) {
  const PlanReadings readings{reportViolations(pp, result.x), resimulation_error};
  return summaryOf(pp, plan, result, setup_seconds, readings, warm_start, joints, diagnosis);
}

std::string layoutJson(const Problem& problem) {
  JsonWriter out(JsonWriter::Layout::kCompact);
  const auto block = [&](const std::string& name, int offset, int size) {
    out.beginObject().key("name").value(name).key("offset").value(offset).key("size").value(size).endObject();
  };
  out.beginObject().key("variables").beginArray();
  for (const VariableBlock& variables : problem.variableBlocks()) block(variables.name, variables.offset, variables.size);
  out.endArray().key("constraints").beginArray();
  for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b)
    block(problem.constraintBlocks()[b]->name(), problem.constraintOffset(b), problem.constraintBlocks()[b]->rows());
  out.endArray().key("jacobian").beginObject();
  out.key("rows").numbers(problem.jacobianPattern().rows).key("cols").numbers(problem.jacobianPattern().cols);
  out.endObject();
  out.key("variable_count").value(problem.variableCount()).key("constraint_count").value(problem.constraintCount());
  return out.endObject().finish();
}

PlanReadings writePlanFiles(OutputFolder& folder, const PlanningProblem& pp, const Plan& plan, const SolverResult& result,
                            double setup_seconds, const SolverResult* warm_start, const std::string& subfolder,
                            const JointSpacePlan* joints, const Diagnosis* diagnosis) {
  // Render everything first: the folder receives whole files only.
  const PlanReadings readings{reportViolations(pp, result.x), resimulationError(pp, plan)};
  const std::string solution = solutionText(pp, plan, result, setup_seconds, readings, warm_start, joints, diagnosis);
  const std::string csv = trajectoryCsv(pp, plan);
  const std::string text = summaryOf(pp, plan, result, setup_seconds, readings, warm_start, joints, diagnosis);
  const std::string layout = layoutJson(pp.problem);
  const std::string joint_csv = joints ? jointsCsv(*joints) : "";
  const std::string in = subfolder.empty() ? "" : subfolder + "/";
  folder.write(in + "trajectory.csv", csv);
  if (joints) folder.write(in + "joints.csv", joint_csv);
  folder.write(in + "summary.txt", text);
  folder.write(in + "layout.json", layout);
  folder.write(in + "solution.json", solution);
  return readings;
}

}  // namespace kleg
