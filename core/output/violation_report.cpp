#include "kleg/core/output/violation_report.h"

#include "kleg/core/output/layout_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

namespace kleg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

/// What one variable of x is, in physical terms.
struct VariableMeaning {
  int knot = -1;
  int interval = -1;
  int leg = -1;
  std::string quantity;  ///< "c_x", "F_z", "S_y", …
  std::string unit;
};

/// Finds the knot, interval and leg of a variable from the layout of x.
class VariableLocator {
 public:
  VariableLocator(const Layout& layout, int variable_count)
      : layout_(layout),
        force_owner_(static_cast<std::size_t>(variable_count), -1),
        foothold_owner_(static_cast<std::size_t>(variable_count), -1) {
    const auto own = [variable_count](std::vector<int>& owner, int first, int value) {
      for (int a = 0; a < 3; ++a)
        if (first >= 0 && first + a < variable_count) owner[static_cast<std::size_t>(first + a)] = value;
    };
    for (std::size_t k = 0; k < layout.force.size(); ++k) own(force_owner_, layout.force[k], static_cast<int>(k));
    for (std::size_t r = 0; r < layout.foothold.size(); ++r)
      own(foothold_owner_, layout.foothold[r], static_cast<int>(r));
  }

  VariableMeaning at(int index) const {
    static const char* const kAxis[] = {"x", "y", "z"};
    static const char* const kAngle[] = {"roll", "pitch", "yaw"};
    VariableMeaning m;
    const int knots = layout_.knot_count;
    const auto state = [&](int first, const char* symbol, const char* unit) {
      if (first < 0 || index < first || index >= first + 3 * knots) return false;
      m.knot = (index - first) / 3;
      m.quantity = std::string(symbol) + "_" + kAxis[(index - first) % 3];
      m.unit = unit;
      return true;
    };
    if (state(layout_.com, "c", "m") || state(layout_.lin_mom, "l", "kg·m/s") ||
        state(layout_.ang_mom, "k", "kg·m²/s"))
      return m;
    if (layout_.orientation >= 0 && index >= layout_.orientation && index < layout_.orientation + 3 * knots) {
      m.knot = (index - layout_.orientation) / 3;
      m.quantity = kAngle[(index - layout_.orientation) % 3];
      m.unit = "rad";
      return m;
    }
    if (index < 0 || index >= static_cast<int>(force_owner_.size())) return m;
    if (const int k = force_owner_[static_cast<std::size_t>(index)]; k >= 0) {
      m.interval = k / layout_.leg_count;
      m.leg = k % layout_.leg_count;
      m.quantity = std::string("F_") + kAxis[index - layout_.force[static_cast<std::size_t>(k)]];
      m.unit = "N";
    } else if (const int r = foothold_owner_[static_cast<std::size_t>(index)]; r >= 0) {
      const ContactRun& run = layout_.schedule->runs()[static_cast<std::size_t>(r)];
      m.interval = run.first;
      m.leg = run.leg;
      m.quantity = std::string("S_") + kAxis[index - layout_.foothold[static_cast<std::size_t>(r)]];
      m.unit = "m";
    }
    return m;
  }

 private:
  const Layout& layout_;
  std::vector<int> force_owner_;     ///< per variable: interval·K + leg of its force, or −1
  std::vector<int> foothold_owner_;  ///< per variable: the run of its foothold, or −1
};

/// Fills phase and time from what is known of the row.
/// `times`: t_i per knot, the optimized times where the durations are variables.
void locate(const Layout& layout, const std::vector<double>& times, int block_phase, int interval, int knot,
            Violation& v) {
  const int last_interval = layout.interval_count - 1;
  v.phase = block_phase >= 0 ? block_phase
            : interval >= 0  ? phaseAt(layout, interval)
            : knot >= 0      ? phaseAt(layout, std::min(knot, last_interval))
                             : -1;
  const auto at = [&](int i) { return times[static_cast<std::size_t>(std::clamp(i, 0, layout.interval_count))]; };
  if (interval >= 0) {
    v.time = at(interval);
  } else if (knot >= 0) {
    v.time = at(knot);
  } else {
    for (const PhaseSpan& span : layout.spans)
      if (span.index == v.phase) v.time = at(span.first_interval);
  }
}

/// Row `r` of constraint block `b`, its `amount` beyond its bounds, located
/// by what the block says of the row and by the variable it concerns.
Violation locatedRow(const PlanningProblem& pp, const VariableLocator& variables, const std::vector<double>& times,
                     std::size_t b, int r, double amount) {
  const Layout& layout = pp.layout;
  const ConstraintBlock& block = *pp.problem.constraintBlocks()[b];
  const RowMeaning meaning = block.describeRow(r);
  Violation v;
  v.block = block.name();
  v.violation = amount;
  v.row = pp.problem.constraintOffset(b) + r;
  v.leg = meaning.leg;
  v.what = meaning.what;
  v.unit = meaning.unit;
  int interval = meaning.interval, knot = meaning.knot;
  if (meaning.variable >= 0) {
    const VariableMeaning owner = variables.at(meaning.variable);
    v.variable = meaning.variable;
    if (interval < 0 && knot < 0) interval = owner.interval, knot = owner.knot;
    if (v.leg < 0) v.leg = owner.leg;
    if (v.what.empty()) v.what = owner.quantity;
    if (v.unit.empty()) v.unit = owner.unit;
  }
  const int block_phase = b < layout.constraint_phase.size() ? layout.constraint_phase[b] : -1;
  locate(layout, times, block_phase, interval, knot, v);
  return v;
}

}  // namespace

ViolationReport reportViolations(const PlanningProblem& pp, const Eigen::VectorXd& x) {
  const Problem& problem = pp.problem;
  const Layout& layout = pp.layout;
  ViolationReport report;
  report.tolerance = pp.scenario->solver.tolerance;
  if (x.size() != problem.variableCount()) {
    report.max_violation = kInf;
    return report;
  }
  const VariableLocator variables(layout, problem.variableCount());
  const std::vector<double> times = layout.knotTimes(x.data());
  std::map<std::tuple<std::string, int, int>, Violation> worst;  // by (block, phase, leg)
  const auto take = [&](Violation v) {
    report.max_violation = std::max(report.max_violation, v.violation);
    if (!(v.violation > report.tolerance)) return;
    ++report.violated;
    auto [at, added] = worst.try_emplace({v.block, v.phase, v.leg}, v);
    if (!added && v.violation > at->second.violation) at->second = std::move(v);
  };

  const Eigen::VectorXd rows = problem.rowViolations(x.data());
  const auto& blocks = problem.constraintBlocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const int offset = problem.constraintOffset(b);
    for (int r = 0; r < blocks[b]->rows(); ++r) {
      const double amount = rows[offset + r];
      if (!(amount > report.tolerance)) {
        report.max_violation = std::max(report.max_violation, amount);
        continue;
      }
      take(locatedRow(pp, variables, times, b, r, amount));
    }
  }

  const Eigen::VectorXd& lower = problem.variableLower();
  const Eigen::VectorXd& upper = problem.variableUpper();
  for (int j = 0; j < problem.variableCount(); ++j) {
    const double below = lower[j] - x[j], above = x[j] - upper[j];
    const double amount = std::isfinite(x[j]) ? std::max({0.0, below, above}) : kInf;
    if (!(amount > report.tolerance)) {
      report.max_violation = std::max(report.max_violation, amount);
      continue;
    }
    const VariableMeaning owner = variables.at(j);
    Violation v;
    v.block = kBoundsBlock;
    v.violation = amount;
    v.variable = j;
    v.leg = owner.leg;
    v.unit = owner.unit;
    const std::string quantity = owner.quantity.empty() ? "x[" + std::to_string(j) + "]" : owner.quantity;
    v.what = !std::isfinite(x[j]) ? quantity
             : below > 0.0        ? quantity + " ≥ " + number("%.6g", lower[j])
                                  : quantity + " ≤ " + number("%.6g", upper[j]);
    locate(layout, times, -1, owner.interval, owner.knot, v);
    take(std::move(v));
  }

  report.groups = static_cast<int>(worst.size());
  for (auto& entry : worst) report.worst.push_back(std::move(entry.second));
  std::sort(report.worst.begin(), report.worst.end(), [](const Violation& a, const Violation& b) {
    if (a.violation != b.violation) return a.violation > b.violation;
    return std::tie(a.row, a.variable) < std::tie(b.row, b.variable);
  });
  if (report.worst.size() > kReportedViolations) report.worst.resize(kReportedViolations);
  return report;
}

namespace {

/// "friction LF, phase 3 support, t = 1.24 s".
std::string placeOf(const PlanningProblem& pp, const Violation& v) {
  const Scenario& s = *pp.scenario;
  std::string text = v.block;
  if (v.leg >= 0 && v.leg < s.robot.legCount()) text += " " + s.robot.legs[static_cast<std::size_t>(v.leg)].name;
  if (v.phase >= 0 && v.phase < static_cast<int>(s.gait.phases.size()))
    text += ", phase " + std::to_string(v.phase) + " " + s.gait.phases[static_cast<std::size_t>(v.phase)]->type();
  return text + ", t = " + number("%.4g", v.time) + " s";
}

}  // namespace

std::string describeViolation(const PlanningProblem& pp, const Violation& v) {
  std::string text = placeOf(pp, v) + ": " + number("%.3g", v.violation);
  if (!v.unit.empty()) text += " " + v.unit;
  if (!v.what.empty()) text += " (" + v.what + ")";
  return text;
}

Violation locateRow(const PlanningProblem& pp, std::size_t block, int row, double amount,
                    const std::vector<double>& times) {
  return locatedRow(pp, VariableLocator(pp.layout, pp.problem.variableCount()), times, block, row, amount);
}

std::string describeRow(const PlanningProblem& pp, std::size_t block, int row) {
  const Violation v = locateRow(pp, block, row, 0.0, pp.layout.knotTimes(pp.problem.initialGuess().data()));
  return placeOf(pp, v) + (v.what.empty() ? "" : " (" + v.what + ")");
}

std::string violationText(const PlanningProblem& pp, const ViolationReport& report) {
  const std::string tolerance = "solver.tolerance " + number("%.3g", report.tolerance);
  if (report.worst.empty()) {
    if (!std::isfinite(report.max_violation))
      return "constraints: cannot be evaluated at the solution\n";
    return "constraints: all hold within " + tolerance + " (worst " + number("%.3e", report.max_violation) +
           ")\n";
  }
  std::string text = "constraints: " + std::to_string(report.violated) + (report.violated == 1 ? " row" : " rows") +
                     " beyond " + tolerance + "; the worst of each block, phase and leg";
  if (report.groups > static_cast<int>(report.worst.size()))
    text += " (" + std::to_string(report.worst.size()) + " of " + std::to_string(report.groups) + ")";
  text += ":\n";
  for (const Violation& v : report.worst) text += "  " + describeViolation(pp, v) + "\n";
  return text;
}

std::string diagnosisText(const Diagnosis& d) {
  std::string text = "diagnosis (the elastic problem, " + d.solver + ": " + statusName(d.status) + " after " +
                     std::to_string(d.iterations) + " iterations in " + number("%.3g", d.seconds) + " s";
  if (d.status != SolverStatus::kConverged) text += "; it did not converge, so the amounts are approximate";
  text += "):\n";
  if (d.findings.empty()) text += "  no constraint family needs slack beyond the dynamics' own rows\n";
  for (const DiagnosisFinding& f : d.findings) text += "  " + f.text + "\n";
  return text;
}

}  // namespace kleg
