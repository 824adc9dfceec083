#include "kleg/tools/simulate/simulation_report.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

#include "kleg/core/output/csv_field.h"
#include "kleg/tools/simulate/mujoco_robot.h"
#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation.h"
#include "kleg/tools/simulate/simulation_plan.h"

namespace kleg::simulate {

std::string simulationCsv(const SimulationPlan& plan, const SimulationRun& run) {
  std::ostringstream csv;
  csv.precision(9);
  csv << "time,base_x,base_y,base_z,base_qx,base_qy,base_qz,base_qw,com_x,com_y,com_z,planned_com_x,planned_com_y,"
         "planned_com_z";
  for (const std::string& joint : plan.joints) csv << ',' << csvField("q_" + joint);
  for (const SimulatedLeg& leg : plan.legs)
    csv << ',' << csvField("force_" + leg.name + "_x") << ',' << csvField("force_" + leg.name + "_y") << ','
        << csvField("force_" + leg.name + "_z");
  for (const SimulatedLeg& leg : plan.legs) csv << ',' << csvField("slip_" + leg.name);
  csv << '\n';
  for (const SimulationSample& s : run.samples) {
    csv << s.time;
    for (double v : s.base) csv << ',' << v;
    for (double v : s.com) csv << ',' << v;
    for (double v : s.planned_com) csv << ',' << v;
    for (double v : s.q) csv << ',' << v;
    for (const auto& f : s.force) csv << ',' << f[0] << ',' << f[1] << ',' << f[2];
    for (double v : s.slip) csv << ',' << v;
    csv << '\n';
  }
  return csv.str();
}

std::string simulationJson(const SimulationPlan& plan, const SimulationRun& run, const SimulateOptions& options) {
  const SimulationSummary& s = run.summary;
  nlohmann::ordered_json out;
  out["solution"] = plan.path;
  out["mujoco_version"] = run.mujoco_version;
  const nlohmann::ordered_json joint_pd = {{"feed_forward", "joints.tau"},
                                           {"natural_frequency", options.natural_frequency},
                                           {"damping_ratio", options.damping_ratio},
                                           {"inertia", run.gains.inertia},
                                           {"kp", run.gains.kp},
                                           {"kd", run.gains.kd}};
  if (options.controller == Controller::kJointPd) {
    out["controller"] = {{"name", "joint_pd"}};
    out["controller"].update(joint_pd);
  } else {
    const WholeBodyGains& w = options.wbc;
    const auto task = [](const TaskGains& gains, double weight) {
      return nlohmann::ordered_json{{"natural_frequency", gains.frequency},
                                    {"damping_ratio", gains.damping_ratio},
                                    {"kp", gains.kp()},
                                    {"kd", gains.kd()},
                                    {"weight", weight}};
    };
    out["controller"] = {{"name", "whole_body_qp"},
                         {"qp", "ProxQP"},
                         {"friction_pyramid", pyramidFriction(plan.friction)},
                         {"com", task(w.com, w.com_weight)},
                         {"orientation", task(w.orientation, w.orientation_weight)},
                         {"swing", task(w.swing, w.swing_weight)},
                         {"posture", task(w.posture, w.posture_weight)},
                         {"force_weight", w.force_weight},
                         {"regularisation", w.regularisation},
                         {"contact_time_constant", w.contact_time_constant},
                         {"fallback", joint_pd}};
  }
  out["rate"] = options.rate;
  out["timestep"] = options.timestep();
  out["friction"] = options.friction.value_or(plan.friction);
  out["contact"] = {{"cone", "elliptic"},
                    {"impratio", ContactModel::kImpratio},
                    {"condim", 3},
                    {"solref", run.solref},
                    {"solimp", run.solimp},
                    {"armature", ContactModel::kArmature},
                    {"foot_radius", run.foot_radius},
                    {"collision_geoms", run.collision_geoms},
                    {"shank_geoms", run.shank_geoms},
                    {"dropped_meshes", run.dropped_meshes}};
  out["settle"] = {{"seconds", s.settle_seconds},
                   {"support_ratio", s.settle_support_ratio},
                   {"base_height_min", s.settle_base_height_min}};
  out["completed"] = !s.fell;
  out["fell"] = s.fell;
  out["fall_height_fraction"] = run.fall_height_fraction;
  if (s.fell) {
    out["fall_time"] = s.fall_time;
    out["fall_reason"] = s.fall_reason;
  }
  out["com_error_max"] = s.com_error_max;
  out["com_error_final"] = s.com_error_final;
  out["orientation_error_max"] = s.orientation_error_max;
  nlohmann::ordered_json slip = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < plan.legs.size(); ++k) slip[plan.legs[k].name] = s.slip_max[k];
  out["slip_max"] = slip;
  nlohmann::ordered_json stances = nlohmann::ordered_json::array();
  for (const StanceSlip& stance : s.stances)
    stances.push_back({{"leg", plan.legs[stance.leg].name},
                       {"start", stance.start},
                       {"end", stance.end},
                       {"touched", stance.touched},
                       {"slip", stance.slip}});
  out["stances"] = stances;
  out["slip_limit"] = run.slip_limit;
  out["slipped"] = s.slipped_stances > 0;
  out["slipped_stances"] = s.slipped_stances;
  out["saturations"] = s.saturations;
  out["contact_mismatches"] = s.contact_mismatches;
  if (options.controller == Controller::kWholeBody)
    out["qp"] = {{"solves", run.qp.solves},
                 {"failures", run.qp.failures},
                 {"median_seconds", run.qp.median_seconds},
                 {"max_seconds", run.qp.max_seconds}};
  out["steps"] = s.steps;
  out["simulated_seconds"] = s.simulated_seconds;
  out["wall_seconds"] = s.wall_seconds;
  out["real_time_factor"] = s.real_time_factor;
  return out.dump(2) + "\n";
}

std::string simulationSummaryText(const SimulationPlan& plan, const SimulationRun& run) {
  const SimulationSummary& s = run.summary;
  char line[512];
  std::string text;
  std::snprintf(line, sizeof line, "settled %.2f s: the feet carry %.1f %% of the weight, the base no lower than %.3f m\n",
                s.settle_seconds, 100.0 * s.settle_support_ratio, s.settle_base_height_min);
  text += line;
  if (s.fell)
    std::snprintf(line, sizeof line, "fell at t = %.3f s: %s\n", s.fall_time, s.fall_reason.c_str());
  else
    std::snprintf(line, sizeof line, "ran the whole plan, %.3f s, without falling\n", plan.time.back());
  text += line;
  std::snprintf(line, sizeof line, "CoM error max %.3f m, final %.3f m; base orientation error max %.3f rad\n",
                s.com_error_max, s.com_error_final, s.orientation_error_max);
  text += line;
  double slip = 0.0;
  for (double v : s.slip_max) slip = std::max(slip, v);
  std::snprintf(line, sizeof line, "slip in stance max %.4f m over %zu stances: ", slip, s.stances.size());
  text += line;
  if (s.slipped_stances > 0)
    std::snprintf(line, sizeof line, "slipped, %ld beyond %.3g m", s.slipped_stances, run.slip_limit);
  else
    std::snprintf(line, sizeof line, "none beyond %.3g m", run.slip_limit);
  text += line;
  std::snprintf(line, sizeof line, "; %ld torques clipped at the effort limit\n", s.saturations);
  text += line;
  if (run.qp.solves > 0) {
    std::snprintf(line, sizeof line, "QP %ld steps, median %.1f µs, worst %.1f µs; %ld without solution (joint PD)\n",
                  run.qp.solves, 1e6 * run.qp.median_seconds, 1e6 * run.qp.max_seconds, run.qp.failures);
    text += line;
  }
  std::snprintf(line, sizeof line, "%ld steps of %.4g ms in %.2f s: %.1f× real time (MuJoCo %s)\n", s.steps,
                1e3 * s.simulated_seconds / std::max(1L, s.steps), s.wall_seconds, s.real_time_factor,
                run.mujoco_version.c_str());
  text += line;
  return text;
}

}  // namespace kleg::simulate
