#include "kleg/core/output/solution_writer.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "kleg/core/output/csv_field.h"
#include "kleg/core/output/layout_text.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/core/terrain/level_pieces.h"
#include "kleg/core/terrain/stones_terrain.h"

namespace kleg {
namespace {

using nlohmann::json;

constexpr int kTerrainSamplesX = 80;       ///< grid of the terrain picture
constexpr int kTerrainSamplesY = 50;
constexpr double kTerrainMargin = 0.5;     ///< [m] around path and footholds

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json vecs(const std::vector<Eigen::Vector3d>& list) {
  json a = json::array();
  for (const auto& v : list) a.push_back(vec(v));
  return a;
}

/// Infinity as null: JSON has no number for it.
json finiteOrNull(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

/// `robot`: what a URDF robot's derivation gave (docs/robots.md); null for a
/// robot written by hand.
json robotJson(const Scenario& s) {
  if (!s.derived_robot || !s.urdf_robot) return nullptr;
  const DerivedRobot& d = *s.derived_robot;
  json inertia = json::array(), legs = json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(vec(d.inertia.row(r).transpose()));
  for (const DerivedLeg& leg : d.legs)
    legs.push_back({{"name", leg.name}, {"frame", leg.frame}, {"nominal", vec(leg.nominal)}, {"range", vec(leg.range)},
                    {"max_normal_force", finiteOrNull(leg.max_normal_force)}, {"foot_radius", leg.foot_radius}});
  return {{"mass", d.mass}, {"inertia", inertia}, {"com", vec(d.com)}, {"nominal_height", d.nominal_height},
          {"legs", legs}, {"urdf", d.urdf_path}, {"sha256", d.urdf_sha256}};
}

json terrainJson(const PlanningProblem& pp, const Plan& plan) {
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

  json xs = json::array(), ys = json::array(), heights = json::array(), allowed = json::array();
  for (int c = 0; c < kTerrainSamplesX; ++c) xs.push_back(lo.x() + (hi.x() - lo.x()) * c / (kTerrainSamplesX - 1));
  for (int r = 0; r < kTerrainSamplesY; ++r) ys.push_back(lo.y() + (hi.y() - lo.y()) * r / (kTerrainSamplesY - 1));
  for (int r = 0; r < kTerrainSamplesY; ++r) {
    json row = json::array(), ok = json::array();
    for (int c = 0; c < kTerrainSamplesX; ++c) {
      const double x = xs[static_cast<std::size_t>(c)], y = ys[static_cast<std::size_t>(r)];
      row.push_back(terrain.height(x, y));
      ok.push_back(terrain.footholdAllowed(x, y));
    }
    heights.push_back(row);
    allowed.push_back(ok);
  }
  // Stepping stones are drawn as they are; their gaps are the ground between.
  const auto* stepping = dynamic_cast<const StonesTerrain*>(&terrain);
  json stones = json::array();
  if (stepping != nullptr)
    for (const Stone& stone : stepping->stones()) {
      json entry = {{"height", stone.height}};
      if (stone.shape == Stone::Shape::circle) {
        entry["circle"] = json::array({stone.center.x(), stone.center.y(), stone.radius});
      } else {
        json vertices = json::array();
        for (const auto& v : stone.vertices) vertices.push_back(json::array({v.x(), v.y()}));
        entry["polygon"] = vertices;
      }
      stones.push_back(entry);
    }
  // Stretches in x along the path's mean y where no foot may stand (gaps).
  json gaps = json::array();
  const double y_mid = 0.5 * (lo.y() + hi.y());
  constexpr int kGapScan = 2000;
  bool open = false;
  double gap_start = 0.0;
  for (int k = 0; k <= kGapScan && stepping == nullptr; ++k) {
    const double x = lo.x() + (hi.x() - lo.x()) * k / kGapScan;
    const bool blocked = !terrain.footholdAllowed(x, y_mid);
    if (blocked && !open) open = true, gap_start = x;
    if (!blocked && open) open = false, gaps.push_back(json::array({gap_start, x}));
  }
  if (open) gaps.push_back(json::array({gap_start, hi.x()}));

  json regions = json::array();
  for (const NoGoRegion& region : env.no_go) {
    if (region.shape() == NoGoRegion::Shape::circle) {
      regions.push_back({{"circle", json::array({region.center().x(), region.center().y(), region.radius()})}});
    } else {
      json vertices = json::array();
      for (const auto& v : region.vertices()) vertices.push_back(json::array({v.x(), v.y()}));
      regions.push_back({{"polygon", vertices}});
    }
  }
  json out = {{"type", terrain.type()},
              {"samples", {{"x", xs}, {"y", ys}, {"height", heights}, {"foothold_allowed", allowed}}},
              {"gaps", gaps},
              {"no_go", regions}};
  if (stepping != nullptr) out["stones"] = stones;
  // Level pieces between edges across x, exactly, for a simulator's ground.
  if (const std::optional<LevelPieces> pieces = levelPiecesOf(terrain))
    out["levels"] = {{"edges", pieces->edges}, {"heights", pieces->heights}};
  return out;
}

/// `swing`: each leg's foot at each knot where it is in the air, null where it is in contact.
json swingJson(const Plan& plan) {
  json knots = json::array();
  for (const auto& feet : swingFeet(plan)) {
    json row = json::array();
    for (const auto& foot : feet) row.push_back(foot ? vec(*foot) : json(nullptr));
    knots.push_back(row);
  }
  return knots;
}

/// The worst violated rows, as docs/outputs.md lists them under `violations`.
json violationsJson(const PlanningProblem& pp, const ViolationReport& report) {
  const Scenario& s = *pp.scenario;
  json list = json::array();
  for (const Violation& v : report.worst)
    list.push_back({{"block", v.block},
                    {"phase", v.phase >= 0 ? json(v.phase) : json(nullptr)},
                    {"leg", v.leg >= 0 ? json(s.robot.legs[static_cast<std::size_t>(v.leg)].name) : json(nullptr)},
                    {"time", v.time},
                    {"violation", v.violation},
                    {"unit", v.unit},
                    {"row", v.row >= 0 ? json(v.row) : json(nullptr)},
                    {"what", v.what}});
  return list;
}

/// A number, or null where it does not exist (a limit the URDF lacks).
json numberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// The findings of the elastic problem, as docs/outputs.md lists them under `diagnosis`.
json diagnosisJson(const PlanningProblem& pp, const Diagnosis& d) {
  const Scenario& s = *pp.scenario;
  json list = json::array();
  for (const DiagnosisFinding& f : d.findings) {
    json legs = json::array();
    for (int leg : f.legs) legs.push_back(s.robot.legs[static_cast<std::size_t>(leg)].name);
    list.push_back({{"family", f.family},
                    {"legs", legs},
                    {"t_start", f.t_start},
                    {"t_end", f.t_end},
                    {"slack", f.slack},
                    {"unit", f.unit},
                    {"parameter", f.parameter.empty() ? json(nullptr) : json(f.parameter)},
                    {"needed", numberOrNull(f.needed)},
                    {"text", f.text}});
  }
  return list;
}

json rows(const std::vector<Eigen::VectorXd>& list) {
  json a = json::array();
  for (const auto& v : list) a.push_back(std::vector<double>(v.data(), v.data() + v.size()));
  return a;
}

template <int Size>
json fixedRows(const std::vector<Eigen::Matrix<double, Size, 1>>& list) {
  json a = json::array();
  for (const auto& v : list) a.push_back(std::vector<double>(v.data(), v.data() + Size));
  return a;
}

json limitsJson(const Eigen::VectorXd& limits) {
  json a = json::array();
  for (Eigen::Index j = 0; j < limits.size(); ++j) a.push_back(numberOrNull(limits[j]));
  return a;
}

json limitCheckJson(const JointSpacePlan& joints, const JointLimitCheck& check) {
  if (check.joint < 0) return nullptr;
  const int leg = joints.leg[static_cast<std::size_t>(check.joint)];
  return {{"joint", joints.names[static_cast<std::size_t>(check.joint)]},
          {"leg", leg >= 0 ? json(joints.legs[static_cast<std::size_t>(leg)]) : json(nullptr)},
          {"time", joints.time[static_cast<std::size_t>(check.knot)]},
          {"value", check.value},
          {"limit", check.limit},
          {"exceeded", check.exceeded}};
}

/// The `joints` block (docs/outputs.md): the plan in joint space and its checks.
json jointsJson(const JointSpacePlan& joints) {
  const JointSpaceChecks checks = checkJointSpace(joints);
  json leg = json::array();
  for (int l : joints.leg) leg.push_back(l >= 0 ? json(joints.legs[static_cast<std::size_t>(l)]) : json(nullptr));
  json j;
  j["names"] = joints.names;
  j["leg"] = leg;
  j["q"] = rows(joints.q);
  j["dq"] = rows(joints.dq);
  j["ddq"] = rows(joints.ddq);
  j["tau"] = rows(joints.tau);
  j["base"] = fixedRows(joints.base);
  j["lower"] = limitsJson(joints.lower);
  j["upper"] = limitsJson(joints.upper);
  j["velocity"] = limitsJson(joints.velocity);
  j["effort"] = limitsJson(joints.effort);
  j["ik_tolerance"] = joints.ik_tolerance;
  j["ik_residual"] = joints.ik_residual;
  j["ik_leg_residual"] = joints.ik_leg_residual;
  j["base_wrench_residual"] = fixedRows(joints.base_wrench_residual);
  j["momentum_mismatch"] = joints.momentum_mismatch;
  j["checks"] = {{"position", limitCheckJson(joints, checks.position)},
                 {"velocity", limitCheckJson(joints, checks.velocity)},
                 {"torque", limitCheckJson(joints, checks.torque)},
                 {"ik_residual", checks.ik_residual},
                 {"base_force", checks.base_force},
                 {"base_moment", checks.base_moment},
                 {"momentum_mismatch", checks.momentum_mismatch},
                 {"warnings", jointSpaceWarnings(joints, checks)}};
  return j;
}

}  // namespace

std::string solutionJson(const PlanningProblem& pp, const Plan& plan, const SolverResult& result, double setup_seconds,
                         const SolverResult* warm_start, const JointSpacePlan* joints, const Diagnosis* diagnosis) {
  const Scenario& s = *pp.scenario;
  json j;
  j["scenario"] = s.name;
  j["model"] = modelName(s.model);
  j["solver"] = result.solver;
  j["status"] = statusName(result.status);
  j["converged"] = result.converged();
  j["message"] = result.message;
  j["iterations"] = result.iterations;
  j["solve_seconds"] = result.seconds;
  j["setup_seconds"] = setup_seconds;
  j["objective"] = result.objective;
  j["objective_terms"] = plan.objective_terms;
  j["max_violation"] = result.max_violation;
  j["violations"] = violationsJson(pp, reportViolations(pp, result.x));
  j["diagnosis"] = diagnosis ? diagnosisJson(pp, *diagnosis) : json(nullptr);
  j["diagnosis_solve"] = diagnosis ? json{{"solver", diagnosis->solver},
                                          {"status", statusName(diagnosis->status)},
                                          {"iterations", diagnosis->iterations},
                                          {"seconds", diagnosis->seconds}}
                                   : json(nullptr);
  if (warm_start)
    j["warm_start"] = {{"model", modelName(Model::point_mass)},
                       {"status", statusName(warm_start->status)},
                       {"iterations", warm_start->iterations},
                       {"seconds", warm_start->seconds},
                       {"objective", warm_start->objective}};
  j["resimulation_error"] = resimulationError(pp, plan);
  j["dt"] = pp.layout.dt;
  j["mass"] = s.robot.mass;
  j["gravity"] = vec(s.environment.gravityVector());
  j["friction"] = s.environment.friction;
  j["max_normal_force"] = s.robot.hasMaxNormalForce() ? json(s.robot.max_normal_force) : json(nullptr);
  json legs = json::array();
  for (const Leg& leg : s.robot.legs) legs.push_back(leg.name);
  j["legs"] = legs;
  // The reach boxes, for figures and programs that check a foot against them.
  json reach = json::array();
  for (const Leg& leg : s.robot.legs) reach.push_back({{"nominal", vec(leg.nominal)}, {"range", vec(leg.range)}});
  j["reach"] = reach;
  if (s.derived_robot) j["robot"] = robotJson(s);
  j["time"] = plan.time;
  if (!plan.durations.empty()) {
    j["durations"] = plan.durations;
    j["written_durations"] = plan.written_durations;
  }
  j["com"] = vecs(plan.com);
  j["lin_mom"] = vecs(plan.lin_mom);
  j["ang_mom"] = vecs(plan.ang_mom);
  if (!plan.orientation.empty()) j["orientation"] = vecs(plan.orientation);
  json contact = json::array(), force = json::array(), foot = json::array();
  for (std::size_t i = 0; i < plan.contact.size(); ++i) {
    json c = json::array();
    for (bool b : plan.contact[i]) c.push_back(b);
    contact.push_back(c);
    force.push_back(vecs(plan.force[i]));
    foot.push_back(vecs(plan.foot[i]));
  }
  j["contact"] = contact;
  j["force"] = force;
  j["foot"] = foot;
  j["swing"] = swingJson(plan);
  json footholds = json::array();
  for (const PlannedFoothold& f : plan.footholds)
    footholds.push_back({{"leg", f.leg},
                         {"first_interval", f.first_interval},
                         {"last_interval", f.last_interval},
                         {"position", vec(f.position)},
                         {"desired", vec(f.desired)}});
  j["footholds"] = footholds;
  j["external_force"] = vecs(plan.external_force);
  j["reference"] = {{"com", vecs(pp.reference.com)},
                    {"lin_mom", vecs(pp.reference.lin_mom)},
                    {"ang_mom", vecs(pp.reference.ang_mom)},
                    {"yaw", pp.reference.yaw}};
  j["problem"] = {{"variables", pp.problem.variableCount()},
                  {"constraints", pp.problem.constraintCount()},
                  {"jacobian_nonzeros", pp.problem.jacobianPattern().nonZeros()},
                  {"hessian_nonzeros", pp.problem.hessianPattern().nonZeros()}};
  j["terrain"] = terrainJson(pp, plan);
  if (joints) j["joints"] = jointsJson(*joints);
  return j.dump(1) + "\n";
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

std::string summaryText(const PlanningProblem& pp, const Plan& plan, const SolverResult& result, double setup_seconds,
                        double resimulation_error, const SolverResult* warm_start, const JointSpacePlan* joints,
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
    std::snprintf(line, sizeof line, "warm start: point_mass, status %s, %d iterations, %.3f s, objective %.10g\n",
                  statusName(warm_start->status), warm_start->iterations, warm_start->seconds, warm_start->objective);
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
                result.max_violation, resimulation_error);
  out << line;
  out << violationText(pp, reportViolations(pp, result.x));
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

std::string layoutJson(const Problem& problem) {
  json variables = json::array(), constraints = json::array();
  for (const VariableBlock& block : problem.variableBlocks())
    variables.push_back({{"name", block.name}, {"offset", block.offset}, {"size", block.size}});
  for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b)
    constraints.push_back({{"name", problem.constraintBlocks()[b]->name()},
                           {"offset", problem.constraintOffset(b)},
                           {"size", problem.constraintBlocks()[b]->rows()}});
  json j;
  j["variables"] = variables;
  j["constraints"] = constraints;
  j["jacobian"] = {{"rows", problem.jacobianPattern().rows}, {"cols", problem.jacobianPattern().cols}};
  j["variable_count"] = problem.variableCount();
  j["constraint_count"] = problem.constraintCount();
  return j.dump() + "\n";
}

void writePlanFiles(OutputFolder& folder, const PlanningProblem& pp, const Plan& plan, const SolverResult& result,
                    double setup_seconds, const SolverResult* warm_start, const std::string& subfolder,
                    const JointSpacePlan* joints, const Diagnosis* diagnosis) {
  // Render everything first: the folder receives whole files only.
  const std::string solution = solutionJson(pp, plan, result, setup_seconds, warm_start, joints, diagnosis);
  const std::string csv = trajectoryCsv(pp, plan);
  const std::string text =
      summaryText(pp, plan, result, setup_seconds, resimulationError(pp, plan), warm_start, joints, diagnosis);
  const std::string layout = layoutJson(pp.problem);
  const std::string joint_csv = joints ? jointsCsv(*joints) : "";
  const std::string in = subfolder.empty() ? "" : subfolder + "/";
  folder.write(in + "trajectory.csv", csv);
  if (joints) folder.write(in + "joints.csv", joint_csv);
  folder.write(in + "summary.txt", text);
  folder.write(in + "layout.json", layout);
  folder.write(in + "solution.json", solution);
}

}  // namespace kleg
