#pragma once
/// Where a plan breaks its constraints, in the problem's own terms: for each
/// constraint block, phase and leg, the worst row beyond the tolerance, with
/// its time and its violation in the row's unit, worst first. A plan that
/// did not converge names what kept it from converging this way
/// (docs/outputs.md, `violations`).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"

namespace kleg {

/// How many (block, phase, leg) groups a report lists at most.
constexpr std::size_t kReportedViolations = 10;

/// The block given for a violated variable bound (F^z ≤ f_max, say).
constexpr const char* kBoundsBlock = "bounds";

/// One violated row (or variable bound), located.
struct Violation {
  std::string block;   ///< the constraint block's name, or kBoundsBlock
  int phase = -1;      ///< the phase's index in the gait, −1 when none
  int leg = -1;        ///< the leg's index, −1 when the row concerns no one leg
  double time = 0.0;   ///< [s] the start of the row's interval, its knot, or the first interval of its foothold
  double violation = 0.0;  ///< how far outside its bounds, in `unit`
  std::string unit;    ///< "N", "m", "kg·m/s", …
  int row = -1;        ///< the row of g, −1 for a variable bound
  int variable = -1;   ///< the bounded variable, or the one variable the row concerns; −1 else
  std::string what;    ///< the row itself: "μ f_n ≥ f_t1", "l_z", "F_z ≤ 800"
};

struct ViolationReport {
  double tolerance = 0.0;      ///< solver.tolerance: what counts as violated
  double max_violation = 0.0;  ///< over every row and bound
  int violated = 0;            ///< rows and bounds beyond the tolerance
  int groups = 0;              ///< (block, phase, leg) with a row beyond it
  /// The worst violation of each (block, phase, leg) beyond the tolerance,
  /// worst first, at most kReportedViolations.
  std::vector<Violation> worst;
};

/// The report of `x` against solver.tolerance of the problem's scenario.
ViolationReport reportViolations(const PlanningProblem& problem, const Eigen::VectorXd& x);

/// "friction LF, phase 3 support, t = 1.24 s: 0.42 N (μ f_n ≥ f_t1)".
std::string describeViolation(const PlanningProblem& problem, const Violation& violation);

/// "friction LF, phase 3 support, t = 1.24 s (μ f_n ≥ f_t1)": row `row` of constraint block
/// `block`, located at the initial guess's times.
std::string describeRow(const PlanningProblem& problem, std::size_t block, int row);

/// The report for people: "constraints: all hold within solver.tolerance
/// 1e-06 (worst 1.5e-10)", or the count of rows beyond it and then
/// describeViolation of each of the worst, one indented line each.
std::string violationText(const PlanningProblem& problem, const ViolationReport& report);

}  // namespace kleg
