#pragma once
/// Where a plan breaks its constraints, in the problem's own terms: for each
/// constraint block, phase and leg, the worst row beyond the tolerance, with
/// its time and its violation in the row's unit, worst first. A plan that
/// did not converge names what kept it from converging this way
/// (docs/outputs.md, `violations`).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/solve/solver_status.h"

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

/// One constraint family that needed slack in the elastic problem
/// (core/diagnosis/, docs/outputs.md `diagnosis`).
struct DiagnosisFinding {
  std::string family;     ///< "friction pyramid", "normal force limit", "reach box", "final state", …
  std::vector<int> legs;  ///< the legs whose rows needed slack, in order; empty when no row is a leg's
  double t_start = 0.0;   ///< [s] the first row with slack
  double t_end = 0.0;     ///< [s] the end of the last one
  double slack = 0.0;     ///< how much more the family needs, in `unit`
  std::string unit;       ///< "N/N" for friction, "N", "m", …
  std::string parameter;  ///< the scenario key that would remove the slack; empty when none
  double needed = std::numeric_limits<double>::quiet_NaN();  ///< its value that would; NaN when none is one number
  std::string text;       ///< the finding in a sentence
};

/// What the elastic problem says of an infeasible solve.
struct Diagnosis {
  std::string solver;  ///< the adapter that solved the elastic problem
  SolverStatus status = SolverStatus::kError;
  int iterations = 0;
  double seconds = 0.0;
  std::vector<DiagnosisFinding> findings;  ///< by the penalty each family paid, largest first
};

/// The report of `x` against solver.tolerance of the problem's scenario.
ViolationReport reportViolations(const PlanningProblem& problem, const Eigen::VectorXd& x);

/// Row `row` of constraint block `block`, `amount` beyond its bounds, located
/// at the times `times` of the knots (Layout::knotTimes).
Violation locateRow(const PlanningProblem& problem, std::size_t block, int row, double amount,
                    const std::vector<double>& times);

/// "friction LF, phase 3 support, t = 1.24 s: 0.42 N (μ f_n ≥ f_t1)".
std::string describeViolation(const PlanningProblem& problem, const Violation& violation);

/// "friction LF, phase 3 support, t = 1.24 s (μ f_n ≥ f_t1)": row `row` of constraint block
/// `block`, located at the initial guess's times.
std::string describeRow(const PlanningProblem& problem, std::size_t block, int row);

/// The report for people: "constraints: all hold within solver.tolerance
/// 1e-06 (worst 1.5e-10)", or the count of rows beyond it and then
/// describeViolation of each of the worst, one indented line each.
std::string violationText(const PlanningProblem& problem, const ViolationReport& report);

/// The diagnosis for people: a heading line with the elastic solve, then
/// each finding's sentence, one indented line each.
std::string diagnosisText(const Diagnosis& diagnosis);

}  // namespace kleg
