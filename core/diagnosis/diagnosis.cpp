#include "kleg/core/diagnosis/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "kleg/core/input/error.h"

namespace kleg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// `value` to two significant digits, upwards where it is what a parameter
/// must grow by.
double twoDigits(double value, bool up = false) {
  if (!(value > 0.0) || !std::isfinite(value)) return value;
  const double step = std::pow(10.0, std::floor(std::log10(value)) - 1.0);
  // Upwards less a thousandth of a step: a slack the solver left a hair above 0.15 is 0.15.
  return (up ? std::ceil(value / step - 1e-3) : std::round(value / step)) * step;
}

std::string rounded(double value, const std::string& unit = "") { return quantityText(twoDigits(value), unit); }

/// A sum of rounded numbers as it is written (0.05 + 0.07 is 0.12, not 0.12000000000000001).
double written(double value) { return std::stod(quantityText(value)); }

/// What the rows of one family with slack add up to.
struct Group {
  Family family = Family::kOther;
  std::vector<bool> legs;
  double t_start = kInf, t_end = -kInf;
  double penalty = 0.0;          ///< Σ c_k s_k: what the family cost the elastic optimum
  double worst = 0.0;            ///< the largest slack, in `unit`
  std::string unit;
  double needed = -kInf;         ///< the parameter's value that removes the slack (reach: of the worst row's axis)
  double squares = 0.0;          ///< Σ s² of the final state's rows in metres
  char axis = 0;                 ///< the reach box's axis of the worst slack
};

std::string legList(const Scenario& s, const std::vector<int>& legs) {
  std::string text;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    if (k > 0) text += k + 1 == legs.size() ? " and " : ", ";
    text += s.robot.legs[static_cast<std::size_t>(legs[k])].name;
  }
  return text;
}

std::string timeRange(double t_start, double t_end) {
  if (t_end - t_start < 1e-9) return "at t = " + quantityText(t_start, "s");
  return "from t = " + quantityText(t_start) + " to " + quantityText(t_end) + " s";
}

/// The sentence of a finding, and its amount and parameter in `f`.
void describe(const Scenario& s, const Group& g, DiagnosisFinding& f) {
  const std::string legs = f.legs.empty() ? "" : " of " + legList(s, f.legs);
  const std::string when = timeRange(f.t_start, f.t_end);
  f.parameter = traitsOf(g.family).parameter;
  // A family whose parameter value no row could say (friction without a
  // positive normal force) is told as plain slack.
  const bool valued = g.family == Family::kFriction || g.family == Family::kForceLimit || g.family == Family::kReach;
  const Family family = valued && !std::isfinite(g.needed) ? Family::kOther : g.family;
  switch (family) {
    case Family::kFriction: {
      const double mu = s.environment.friction;
      f.slack = g.needed - mu;
      f.needed = written(mu + twoDigits(f.slack, true));
      f.unit = "N/N";
      f.text = "the friction pyramid" + legs + " needs " + quantityText(twoDigits(f.slack, true), "N/N") +
               " more than μ = " + quantityText(mu) + " allows " + when +
               ": raise environment.friction to at least " + quantityText(f.needed) + ", or slow the walk";
      return;
    }
    case Family::kForceLimit: {
      const double f_max = s.robot.max_normal_force;
      f.slack = g.needed - f_max;
      f.needed = written(f_max + twoDigits(f.slack, true));
      f.text = "the normal force" + legs + " needs " + quantityText(twoDigits(f.slack, true), "N") +
               " more than robot.max_normal_force = " + quantityText(f_max, "N") + " allows " + when +
               ": raise robot.max_normal_force to at least " + quantityText(f.needed, "N") + ", or lighten the robot";
      return;
    }
    case Family::kReach: {
      f.needed = written(g.needed - f.slack + twoDigits(f.slack, true));  // the box's half size and what it lacks
      f.parameter += std::string(" ") + g.axis;
      f.text = "the reach box" + legs + " needs " + quantityText(twoDigits(f.slack, true), "m") + " more in " +
               g.axis + " " + when + ": raise range " + g.axis + " of robot.legs to at least " +
               quantityText(f.needed, "m") + ", or change robot.nominal_height or the stride";
      return;
    }
    case Family::kFinalState:
      if (g.squares > 0.0) f.slack = std::sqrt(g.squares), f.unit = "m";
      f.text = "the final state misses task.final by " + rounded(f.slack, f.unit) + " " + when +
               ": bring task.goal closer, or give the walk more time";
      return;
    case Family::kTerrainContact:
      f.text = "the feet" + legs + " stay up to " + rounded(f.slack, f.unit) + " off the terrain " + when +
               ": the legs cannot reach the ground";
      return;
    default:
      f.text = "the " + std::string(traitsOf(g.family).name) + " rows" + legs + " need up to " +
               rounded(f.slack, f.unit) + " of slack " + when + (f.parameter.empty() ? "" : ": see " + f.parameter);
      return;
  }
}

}  // namespace

bool needsDiagnosis(const PlanningProblem& pp, const SolverResult& result) {
  if (result.x.size() != pp.problem.variableCount()) return false;
  if (result.status == SolverStatus::kInfeasible) return true;
  return !result.converged() && result.usable() && result.max_violation > pp.scenario->solver.tolerance;
}

SolverOptions diagnosisOptions(const SolverOptions& failed_options, const SolverResult& failed) {
  SolverOptions options = failed_options;
  options.max_iterations = std::max(kDiagnosisIterationFactor * failed.iterations, kDiagnosisMinIterations);
  options.verbose = false;
  options.warm_start.clear();
  return options;
}

Diagnosis diagnose(const PlanningProblem& pp, const SolverResult& failed, const SolverOptions& failed_options,
                   const ElasticSolve& solve, Eigen::VectorXd* least_infeasible) {
  const ElasticProblem elastic = elasticProblem(pp);
  // From the plan's own start, not from the failed solution: a point of
  // local infeasibility is often far from anything feasible (a robot that
  // fell), and the elastic problem is feasible from anywhere.
  const SolverResult result =
      solve(elastic.problem, diagnosisOptions(failed_options, failed), elastic.problem.initialGuess());
  Diagnosis diagnosis;
  diagnosis.solver = result.solver;
  diagnosis.status = result.status;
  diagnosis.iterations = result.iterations;
  diagnosis.seconds = result.seconds;
  if (result.usable() && result.x.size() == elastic.problem.variableCount())
    diagnosis.findings = findingsOf(pp, elastic, result.x);
  if (least_infeasible && result.converged() && result.x.size() == elastic.problem.variableCount())
    *least_infeasible = result.x.head(elastic.slack_offset);
  return diagnosis;
}

std::vector<DiagnosisFinding> findingsOf(const PlanningProblem& pp, const ElasticProblem& elastic,
                                         const Eigen::VectorXd& x) {
  const Scenario& s = *pp.scenario;
  const Layout& layout = pp.layout;
  const Problem& problem = elastic.problem;
  const int n = elastic.slack_offset;
  const std::vector<double> times = layout.knotTimes(x.data());
  const Eigen::VectorXd& c = problem.linearCost();
  std::map<Family, Group> groups;
  std::map<std::size_t, Eigen::VectorXd> values;  // g of the plan's blocks at x, as needed
  const auto rowsOf = [&](std::size_t b) -> const Eigen::VectorXd& {
    auto [at, added] = values.try_emplace(b);
    if (added) {
      const ConstraintBlock& block = *pp.problem.constraintBlocks()[b];
      at->second.resize(block.rows());
      block.values(x.data(), at->second.data());
    }
    return at->second;
  };

  for (std::size_t k = 0; k < elastic.slacks.size(); ++k) {
    const SlackVariable& slack = elastic.slacks[k];
    const int index = n + static_cast<int>(k);
    const double amount = x[index];
    if (!(amount > kSlackShare * slack.scale)) continue;
    const ConstraintBlock& block = *problem.constraintBlocks()[slack.block];
    Violation v;
    if (static_cast<int>(slack.block) == elastic.force_limit_block) {
      // F^z of interval i and leg λ: the layout's force index.
      const int force = block.describeRow(slack.row).variable - 2;
      const auto at = std::find(layout.force.begin(), layout.force.end(), force);
      const int k_force = static_cast<int>(at - layout.force.begin());
      v.leg = k_force % layout.leg_count;
      v.time = times[static_cast<std::size_t>(k_force / layout.leg_count)];
      v.unit = "N";
    } else {
      v = locateRow(pp, slack.block, slack.row, amount, times);
    }
    Group& g = groups[slack.family];
    g.family = slack.family;
    g.legs.resize(static_cast<std::size_t>(layout.leg_count), false);
    if (v.leg >= 0 && v.leg < layout.leg_count) g.legs[static_cast<std::size_t>(v.leg)] = true;
    g.t_start = std::min(g.t_start, v.time);
    g.t_end = std::max(g.t_end, v.time + (traitsOf(slack.family).sampled ? layout.dt : 0.0));
    g.penalty += c[index] * amount;
    const double bound = slack.sign > 0 ? block.upper()[slack.row] : block.lower()[slack.row];
    if (amount > g.worst) {
      g.worst = amount;
      g.unit = v.unit;
      // The reach the worst row needs: its box's half size (its scale) and the slack beyond it.
      const std::size_t box = v.what.find("reach box ");
      if (box != std::string::npos && box + 10 < v.what.size()) g.axis = v.what[box + 10];
      if (slack.family == Family::kReach) g.needed = slack.scale + amount;
    }
    switch (slack.family) {
      case Family::kFriction: {
        // Rows μ f_n − f_t1 and μ f_n + f_t1 of the contact give f_n; the
        // row met with slack s needs μ + s / f_n.
        const double mu = s.environment.friction;
        const int per = block.rows() >= 5 && block.describeRow(4).what.find("f_max") != std::string::npos ? 5 : 4;
        const Eigen::VectorXd& g_rows = rowsOf(slack.block);
        const int first = slack.row / per * per;
        const double normal = (g_rows[first] + g_rows[first + 1]) / (2.0 * mu);
        if (normal > 0.0) g.needed = std::max(g.needed, mu + amount / normal);
        break;
      }
      case Family::kForceLimit:
        g.needed = std::max(g.needed, bound + amount);
        break;
      case Family::kFinalState:
        if (v.unit == "m") g.squares += amount * amount;
        break;
      default:
        break;
    }
  }

  std::vector<std::pair<double, DiagnosisFinding>> ranked;
  for (const auto& [family, g] : groups) {
    DiagnosisFinding f;
    f.family = traitsOf(family).name;
    for (int leg = 0; leg < layout.leg_count; ++leg)
      if (g.legs[static_cast<std::size_t>(leg)]) f.legs.push_back(leg);
    f.t_start = g.t_start;
    f.t_end = g.t_end;
    f.slack = g.worst;
    f.unit = g.unit;
    describe(s, g, f);
    ranked.emplace_back(g.penalty, std::move(f));
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<DiagnosisFinding> findings;
  for (auto& entry : ranked) findings.push_back(std::move(entry.second));
  return findings;
}

void adoptElasticOptimum(const Problem& problem, Eigen::VectorXd least_infeasible, SolverResult& result) {
  if (result.status != SolverStatus::kInfeasible || least_infeasible.size() != result.x.size()) return;
  result.x = std::move(least_infeasible);
  result.objective = problem.objective(result.x.data());
  result.max_violation = problem.maxViolation(result.x.data());
  result.row_multipliers.resize(0);
  result.lower_multipliers.resize(0);
  result.upper_multipliers.resize(0);
}

}  // namespace kleg
