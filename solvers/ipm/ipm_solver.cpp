#include "kleg/solvers/ipm/ipm_solver.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kleg/solvers/evaluation_failure.h"
#include "kleg/solvers/ipm/interior_point.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/kkt_cache.h"
#include "kleg/solvers/progress.h"
#include "kleg/solvers/result_tail.h"
#include "kleg/solvers/stopwatch.h"

namespace kleg {

namespace {

// The scenario's section of kleg-ipm: solver.ipm.<key>.
constexpr const char* kSection = "ipm";

/// IpmOptions from the defaults and the section's settings, or the first
/// setting refused.
RefusedSetting readSettings(const std::string& solver, const SolverOptions& options, IpmOptions& ipm) {
  const std::vector<BackendSetting>& settings = options.backend_settings;
  const int count = static_cast<int>(settings.size());
  for (int i = 0; i < count; ++i) {
    const BackendSetting& s = settings[i];
    if (s.section != kSection) return foreignSetting(solver, options, i);
    const IpmOptions::Field* field = IpmOptions::find(s.key);
    if (!field) {
      RefusedSetting unknown(i, "unknown key");
      for (const IpmOptions::Field& f : IpmOptions::fields()) unknown.known.push_back(f.name);
      return unknown;
    }
    for (int k = 0; k < i; ++k)
      if (settings[k].section == s.section && settings[k].key == s.key) return {i, "given twice"};
    if (const std::string why = ipm.set(*field, s.value); !why.empty()) return {i, why};
  }
  const std::string invalid = ipm.validate();
  if (invalid.empty()) return {};
  // "key: why" at that key's setting; a rule between two keys, at the last setting.
  const std::string key = invalid.substr(0, invalid.find(':'));
  for (int i = count - 1; i >= 0; --i)
    if (settings[i].key == key) return {i, invalid.substr(key.size() + 2)};
  return {count - 1, invalid};
}

}  // namespace

RefusedSetting IpmSolver::checkOptions(const SolverOptions& options) const {
  IpmOptions ipm;
  return readSettings(name(), options, ipm);
}

SolverResult IpmSolver::solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint* start,
                                  StartPoint* end, StagedKkt* prepared, bool warm) const {
  Stopwatch stopwatch;
  if (const std::string invalid = options.validate(); !invalid.empty())
    return refuseSolve(name(), problem, options, stopwatch, invalid);
  IpmOptions ipm;
  if (const RefusedSetting refused = readSettings(name(), options, ipm); refused.index >= 0) {
    const BackendSetting& s = options.backend_settings[refused.index];
    return refuseSolve(name(), problem, options, stopwatch,
                       "kleg-ipm: solver." + s.section + "." + s.key + ": " + refused.why);
  }
  if (start && (start->x.size() != problem.variableCount() || start->row_multipliers.size() != problem.constraintCount() ||
                start->lower_multipliers.size() != problem.variableCount() ||
                start->upper_multipliers.size() != problem.variableCount()))
    return refuseSolve(name(), problem, options, stopwatch, "kleg-ipm: the start point does not fit the problem");
  if (start && warm) ipm.bound_push = ipm.warm_start_bound_push;  // the start's push, and only its
  ProgressPrinter progress(options, name());
  EvaluationFailure failure;
  InteriorPoint method(problem, options, ipm, progress, stopwatch, failure, prepared);
  SolverResult result = finishSolve(name(), problem, options, stopwatch, failure, method.run(start, end));
  result.linear_algebra = method.linearAlgebra();
  return result;
}

namespace {

// A start on or beyond a bound takes its multiplier there as at this slack.
constexpr double kLeastStartSlack = 1e-8;

SolverResult withMultipliers(SolverResult result, StartPoint& end, const Problem& problem) {
  if (end.x.size() == problem.variableCount()) {
    result.row_multipliers = std::move(end.row_multipliers);
    result.lower_multipliers = std::move(end.lower_multipliers);
    result.upper_multipliers = std::move(end.upper_multipliers);
    result.barrier = end.barrier;
  }
  return result;
}

/// The analysis of one Problem's fronts, kept between its solves.
struct IpmWorkspace : SolverWorkspace {
  std::unique_ptr<StagedKkt> kkt;
};

}  // namespace

std::unique_ptr<SolverWorkspace> IpmSolver::prepare(const Problem& problem) const {
  auto workspace = std::make_unique<IpmWorkspace>();
  workspace->kkt =
      std::make_unique<StagedKkt>(problem, fixedVariables(problem.variableLower(), problem.variableUpper()));
  return workspace;
}

SolverResult IpmSolver::solvePrepared(const Problem& problem, const SolverOptions& options, const StartPoint& start,
                                      SolverWorkspace* workspace) const {
  auto* prepared = dynamic_cast<IpmWorkspace*>(workspace);
  return solveFromPoint(problem, options, start, prepared ? prepared->kkt.get() : nullptr);
}

SolverResult IpmSolver::solve(const Problem& problem, const SolverOptions& options) const {
  StartPoint end;
  return withMultipliers(solveFrom(problem, options, nullptr, &end), end, problem);
}

SolverResult IpmSolver::solveFrom(const Problem& problem, const SolverOptions& options, const StartPoint& start) const {
  return solveFromPoint(problem, options, start, nullptr);
}

SolverResult IpmSolver::solveFromPoint(const Problem& problem, const SolverOptions& options, const StartPoint& start,
                                       StagedKkt* prepared) const {
  if (const std::string mismatch = startMismatch(problem, start); !mismatch.empty())
    return refuseSolve(name(), problem, options, Stopwatch{}, "kleg-ipm: " + mismatch);
  StartPoint point;
  point.x = start.x;
  IpmOptions ipm;  // its μ₀; bad settings are refused by the solve below
  (void)readSettings(name(), options, ipm);
  point.barrier = start.barrier > 0.0 ? start.barrier : ipm.mu_init;
  if (start.hasMultipliers()) {
    point.row_multipliers = start.row_multipliers;
    point.lower_multipliers = start.lower_multipliers;
    point.upper_multipliers = start.upper_multipliers;
  } else {
    // As from the initial guess: no row multipliers, the bounds' on the
    // central path z = μ / slack.
    const Eigen::VectorXd &lower = problem.variableLower(), &upper = problem.variableUpper();
    const auto central = [&](double slack) { return point.barrier / std::max(slack, kLeastStartSlack); };
    point.row_multipliers = Eigen::VectorXd::Zero(problem.constraintCount());
    point.lower_multipliers = Eigen::VectorXd::Zero(problem.variableCount());
    point.upper_multipliers = Eigen::VectorXd::Zero(problem.variableCount());
    for (Eigen::Index j = 0; j < start.x.size(); ++j) {
      if (std::isfinite(lower[j])) point.lower_multipliers[j] = central(start.x[j] - lower[j]);
      if (std::isfinite(upper[j])) point.upper_multipliers[j] = central(upper[j] - start.x[j]);
    }
  }
  StartPoint end;
  return withMultipliers(solveFrom(problem, options, &point, &end, prepared, start.hasMultipliers()), end, problem);
}

}  // namespace kleg
