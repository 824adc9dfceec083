#pragma once
/// The files of a plan (docs/outputs.md): solution.json for programs,
/// trajectory.csv for spreadsheets, summary.txt for people, layout.json for
/// the layout picture.

#include <string>

#include "kleg/core/output/joint_space_plan.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/plan.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/solve/solver_result.h"

namespace kleg {

/// solution.json as text; `warm_start` is the point-mass solve that started
/// this one, if any; `joints` the plan in joint space of a URDF robot, if any;
/// `diagnosis` the elastic problem's reading of a failed solve, if one ran.
std::string solutionJson(const PlanningProblem& problem, const Plan& plan, const SolverResult& result, double setup_seconds,
                         const SolverResult* warm_start = nullptr, const JointSpacePlan* joints = nullptr,
                         const Diagnosis* diagnosis = nullptr);
/// One row per knot with units in the header: t, com, lin_mom, ang_mom (roll,
/// pitch, yaw for rigid_body), then contact, force and foot per leg; nan where
/// a value does not exist (docs/outputs.md).
std::string trajectoryCsv(const PlanningProblem& problem, const Plan& plan);
/// One row per knot of the plan in joint space: t, the base pose, then q,
/// dq, ddq and tau per joint, the IK residual, the base wrench residual and
/// the momentum mismatch; nan at knot N where a value is per interval.
std::string jointsCsv(const JointSpacePlan& joints);
/// A human summary: problem size, solve, objective terms, violations (and
/// their diagnosis), footholds (and the joint-space checks).
std::string summaryText(const PlanningProblem& problem, const Plan& plan, const SolverResult& result, double setup_seconds,
                        double resimulation_error, const SolverResult* warm_start = nullptr,
                        const JointSpacePlan* joints = nullptr, const Diagnosis* diagnosis = nullptr);
/// Variable and constraint blocks with offsets, and the Jacobian pattern.
std::string layoutJson(const Problem& problem);

/// What solution.json, summary.txt and the command's own report all state,
/// found once for them.
struct PlanReadings {
  ViolationReport violations;
  double resimulation_error = 0.0;
};

/// Writes solution.json, trajectory.csv, summary.txt and layout.json into
/// `folder` (into its `subfolder` when one is named), and joints.csv with a
/// plan in joint space, to be committed with whatever else goes there.
/// Returns the readings the files state.
PlanReadings writePlanFiles(OutputFolder& folder, const PlanningProblem& problem, const Plan& plan,
                            const SolverResult& result, double setup_seconds, const SolverResult* warm_start = nullptr,
                            const std::string& subfolder = "", const JointSpacePlan* joints = nullptr,
                            const Diagnosis* diagnosis = nullptr);

}  // namespace kleg
