#pragma once
/// The files of a plan (SPEC section 6): solution.json for programs,
/// trajectory.csv for spreadsheets, summary.txt for people, layout.json for
/// the layout picture.

#include <string>
#include <vector>

#include "kleg/core/plan.h"
#include "kleg/core/planning_problem.h"

namespace kleg {

/// How the solve went, in the words solution.json uses (core knows no solver).
struct SolveSummary {
  std::string solver;
  std::string status;   ///< converged, acceptable, max_iterations, ...
  bool converged = false;
  std::string message;
  int iterations = 0;
  double solve_seconds = 0.0;
  double setup_seconds = 0.0;
  double objective = 0.0;
  double max_violation = 0.0;
};

/// solution.json as text.
std::string solutionJson(const PlanningProblem& problem, const Plan& plan, const SolveSummary& summary);
/// One row per knot: t, com, lin_mom, ang_mom, then force and foot per leg (interval i; empty at the last knot).
std::string trajectoryCsv(const PlanningProblem& problem, const Plan& plan);
/// A human summary: problem size, solve, objective terms, footholds.
std::string summaryText(const PlanningProblem& problem, const Plan& plan, const SolveSummary& summary,
                        double resimulation_error);
/// Variable and constraint blocks with offsets, and the Jacobian pattern.
std::string layoutJson(const Problem& problem);

/// Writes solution.json, trajectory.csv, summary.txt and layout.json into
/// `folder` (created if needed); returns the paths written.
std::vector<std::string> writePlanFiles(const std::string& folder, const PlanningProblem& problem, const Plan& plan,
                                        const SolveSummary& summary);

}  // namespace kleg
