#include "kleg/core/diagnosis/elastic_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "kleg/core/diagnosis/upper_bound_rows.h"
#include "kleg/core/nlp/elastic_constraint.h"

namespace kleg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The unit of row `r` of `block`: its own, or that of the variable it concerns.
std::string unitOf(const Layout& layout, const ConstraintBlock& block, int r) {
  const RowMeaning meaning = block.describeRow(r);
  if (!meaning.unit.empty() || meaning.variable < 0) return meaning.unit;
  const int j = meaning.variable;
  const auto in = [&](int first) { return first >= 0 && j >= first && j < first + 3 * layout.knot_count; };
  if (in(layout.com)) return "m";
  if (in(layout.lin_mom)) return "kg·m/s";
  if (in(layout.ang_mom)) return "kg·m²/s";
  if (in(layout.orientation)) return "rad";
  return "";
}

/// The scales of a plan: m g for forces, the mean half size of the reach
/// boxes for lengths, and the momenta of a mass m moving at √(g L).
struct Scales {
  double force = 1.0, length = 1.0, momentum = 1.0, angular_momentum = 1.0, time = 1.0;

  explicit Scales(const PlanningProblem& pp) {
    const Scenario& s = *pp.scenario;
    force = s.robot.mass * s.environment.gravity;
    double sum = 0.0;
    int count = 0;
    for (const Leg& leg : s.robot.legs)
      for (int a = 0; a < 3; ++a, ++count) sum += leg.range[a];
    if (count > 0 && sum > 0.0) length = sum / count;
    momentum = s.robot.mass * std::sqrt(s.environment.gravity * length);
    angular_momentum = momentum * length;
    time = pp.layout.dt;
  }

  double of(const std::string& unit) const {
    if (unit == "N") return force;
    if (unit == "m") return length;
    if (unit == "kg·m/s") return momentum;
    if (unit == "kg·m²/s") return angular_momentum;
    if (unit == "s") return time;
    return 1.0;
  }
};

}  // namespace

ElasticProblem elasticProblem(const PlanningProblem& pp, double objective_weight) {
  const Problem& plan = pp.problem;
  const Layout& layout = pp.layout;
  const Scales scales(pp);
  const int n = plan.variableCount();
  const double share = layout.interval_count > 0 ? 1.0 / layout.interval_count : 1.0;  // dt/T

  ElasticProblem elastic{Problem({}, {}, {}), n, {}, -1};
  std::vector<VariableBlock> variables = plan.variableBlocks();

  // F^z ≤ f_max: from bounds of the plan's problem to rows.
  std::vector<int> limited;
  std::vector<double> limits;
  for (int force : layout.force) {
    if (force < 0 || !std::isfinite(plan.variableUpper()[force + 2])) continue;
    limited.push_back(force + 2);
    limits.push_back(plan.variableUpper()[force + 2]);
    VariableBlock& block = variables[plan.variableBlockOf(force + 2)];
    block.upper[force + 2 - block.offset] = kInf;
  }
  std::unique_ptr<const ConstraintBlock> force_limit;
  if (!limited.empty())
    force_limit = std::make_unique<UpperBoundRows>(kForceLimitBlock, limited, limits, "F_z ≤ f_max", "N");

  std::vector<const ConstraintBlock*> originals;
  for (const auto& block : plan.constraintBlocks()) originals.push_back(block.get());
  if (force_limit) originals.push_back(force_limit.get());

  // The rows' variables, for the stage of their slacks.
  std::vector<std::vector<int>> columns(static_cast<std::size_t>(plan.constraintCount()));
  const SparsityPattern& pattern = plan.jacobianPattern();
  for (std::size_t k = 0; k < pattern.rows.size(); ++k)
    columns[static_cast<std::size_t>(pattern.rows[k])].push_back(pattern.cols[k]);
  StageMap stages = plan.stages();
  const auto stageOf = [&](std::size_t b, int r) {
    StageSpan span{stages.stage_count - 1, 0};
    const auto widen = [&](int j) {
      span.first = std::min(span.first, stages.spans[static_cast<std::size_t>(j)].first);
      span.last = std::max(span.last, stages.spans[static_cast<std::size_t>(j)].last);
    };
    if (b < plan.constraintBlocks().size())
      for (int j : columns[static_cast<std::size_t>(plan.constraintOffset(b) + r)]) widen(j);
    else
      widen(limited[static_cast<std::size_t>(r)]);
    if (span.first > span.last) span = {0, stages.stage_count - 1};  // a row of no variable
    return span;
  };

  std::vector<std::unique_ptr<ConstraintBlock>> blocks;
  std::vector<double> linear;
  int next = n;
  for (std::size_t b = 0; b < originals.size(); ++b) {
    const ConstraintBlock& original = *originals[b];
    std::vector<int> plus(static_cast<std::size_t>(original.rows()), -1), minus = plus;
    const int first = next;
    for (int r = 0; r < original.rows(); ++r) {
      const Family family = familyOf(original.name(), original.describeRow(r).what);
      if (family == Family::kHard) continue;
      const FamilyTraits& traits = traitsOf(family);
      const double lower = original.lower()[r], upper = original.upper()[r];
      // A reach row's own box gives its length scale: half its size.
      const double scale = family == Family::kReach && std::isfinite(lower) && std::isfinite(upper) && upper > lower
                               ? 0.5 * (upper - lower)
                               : scales.of(unitOf(layout, original, r));
      const double weight = traits.weight * (traits.sampled ? share : 1.0) / scale;
      for (int sign : {1, -1}) {
        if (!std::isfinite(sign > 0 ? upper : lower)) continue;
        (sign > 0 ? plus : minus)[static_cast<std::size_t>(r)] = next++;
        elastic.slacks.push_back({b, r, sign, family, scale});
        linear.push_back(weight);
        stages.spans.push_back(stageOf(b, r));
      }
    }
    if (next > first) {
      VariableBlock slack;
      slack.name = "slack " + original.name();
      slack.offset = first;
      slack.size = next - first;
      slack.lower = Eigen::VectorXd::Zero(slack.size);
      slack.upper = Eigen::VectorXd::Constant(slack.size, kInf);
      slack.initial = Eigen::VectorXd::Zero(slack.size);
      slack.element_size = 1;
      variables.push_back(std::move(slack));
    }
    if (&original == force_limit.get())
      blocks.push_back(std::make_unique<ElasticConstraint>(std::move(force_limit), std::move(plus), std::move(minus)));
    else
      blocks.push_back(std::make_unique<ElasticConstraint>(original, std::move(plus), std::move(minus)));
  }
  if (!limited.empty()) elastic.force_limit_block = static_cast<int>(plan.constraintBlocks().size());

  std::vector<QuadraticCost> costs = plan.costBlocks();
  for (QuadraticCost& cost : costs) cost.weight *= objective_weight;
  elastic.problem = Problem(std::move(variables), std::move(blocks), std::move(costs));
  Eigen::VectorXd c = Eigen::VectorXd::Zero(next);
  for (std::size_t k = 0; k < linear.size(); ++k) c[n + static_cast<int>(k)] = linear[k];
  elastic.problem.setLinearCost(c);
  elastic.problem.setStages(std::move(stages));
  elastic.problem.setInitialGuess(elasticStart(elastic, plan.initialGuess()));
  return elastic;
}

Eigen::VectorXd elasticStart(const ElasticProblem& elastic, const Eigen::VectorXd& x) {
  const Problem& problem = elastic.problem;
  const int n = elastic.slack_offset;
  Eigen::VectorXd start = problem.initialGuess();
  start.head(n) = x;
  start.tail(problem.variableCount() - n).setZero();
  // With every slack 0, g(x) − s⁺ + s⁻ is g(x): each slack takes its row's excess.
  Eigen::VectorXd g(problem.constraintCount());
  if (!problem.constraints(start.data(), g.data())) return start;
  for (std::size_t k = 0; k < elastic.slacks.size(); ++k) {
    const SlackVariable& s = elastic.slacks[k];
    const int row = problem.constraintOffset(s.block) + s.row;
    const double excess = s.sign > 0 ? g[row] - problem.constraintUpper()[row] : problem.constraintLower()[row] - g[row];
    start[n + static_cast<int>(k)] = std::max(0.0, excess);
  }
  return start;
}

}  // namespace kleg
