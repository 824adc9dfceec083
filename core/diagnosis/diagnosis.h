#pragma once
/// The diagnosis of an infeasible solve (docs/solvers.md, "Diagnosis"): the
/// elastic problem solved from the failed solution, and what its slacks
/// say, family by family, with the parameter that would remove them.
/// Core knows no solver: whoever runs the solve hands one in.

#include <functional>

#include "kleg/core/diagnosis/elastic_problem.h"
#include "kleg/core/output/violation_report.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/solve/solver_options.h"
#include "kleg/core/solve/solver_result.h"

namespace kleg {

/// A slack counts where it exceeds this share of its family's scale.
constexpr double kSlackShare = 1e-3;
/// The diagnosis may take this many times the failed solve's iterations…
constexpr int kDiagnosisIterationFactor = 3;
/// …and at least this many.
constexpr int kDiagnosisMinIterations = 50;

/// Solves `problem` with `options` from `start`.
using ElasticSolve =
    std::function<SolverResult(const Problem& problem, const SolverOptions& options, const Eigen::VectorXd& start)>;

/// Whether `result` asks for a diagnosis: infeasible, or not converged with
/// a usable solution whose violation exceeds solver.tolerance.
bool needsDiagnosis(const PlanningProblem& problem, const SolverResult& result);

/// The elastic solve's options: the failed solve's, quiet, with
/// max(3 × its iterations, 50) iterations.
SolverOptions diagnosisOptions(const SolverOptions& failed_options, const SolverResult& failed);

/// Solves the elastic problem of `problem` from the plan's start with
/// `solve` and reads its slacks. Where the elastic solve converged and
/// `least_infeasible` is given, it gets the plan's variables at the elastic
/// optimum: the plan nearest to feasible by the families' weights, which
/// meets the hard rows and misses exactly what the findings name.
Diagnosis diagnose(const PlanningProblem& problem, const SolverResult& failed, const SolverOptions& failed_options,
                   const ElasticSolve& solve, Eigen::VectorXd* least_infeasible = nullptr);

/// Where `result` stopped infeasible, at a point of local infeasibility (one
/// of many, which need not miss what the diagnosis names: restoration weighs
/// every row alike), it becomes the elastic optimum `least_infeasible` from
/// diagnose(), with that point's objective and violation and no multipliers.
/// Any other result, or an empty optimum, is left as it is.
void adoptElasticOptimum(const Problem& problem, Eigen::VectorXd least_infeasible, SolverResult& result);

/// The findings of the elastic solution `x` (of elastic.problem's size).
std::vector<DiagnosisFinding> findingsOf(const PlanningProblem& problem, const ElasticProblem& elastic,
                                         const Eigen::VectorXd& x);

}  // namespace kleg
