#pragma once
/// Receding-horizon replanning: the plan of a scenario re-solved over the
/// window [t_k, min(t_k + H, T)] from a measured state and the feet that are
/// down, with the references of the whole plan at absolute time, each solve
/// started from the previous solution shifted to the new window: x and,
/// for the solvers that take them, the multipliers. A window's problem is
/// assembled once per shape (core/problem/window_update.h) and updated in
/// place for every later window of that shape; prepare() does the
/// assembly, and the solver's analysis of the shape, ahead of the loop.

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "kleg/core/problem/elastic_start.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/solve/solver_options.h"
#include "kleg/core/solve/solver_result.h"
#include "kleg/solvers/solver.h"
#include "kleg/replan/plant.h"

namespace kleg {

/// H when none is given [s] (or the plan's length, T − t_0, if shorter).
constexpr double kDefaultHorizon = 0.6;

struct ReplanSettings {
  /// H [s], from one interval to the plan's length; the window is cut to
  /// whole intervals. Empty: kDefaultHorizon, or the plan's length if shorter.
  std::optional<double> horizon;
  bool warm_start = true;   ///< start from the previous solution, shifted
  bool warm_multipliers = true;  ///< with its multipliers, where the solver takes them
  /// The least barrier μ a warm start resumes at (interior point solvers).
  /// The shifted point is all but optimal, its new last tick aside: resuming
  /// near the last solve's own μ (about 2e-7 at a tolerance of 1e-6) takes
  /// 2.9 iterations a tick on quadruped_mpc, against 3.4 from 1e-6 and 4.0
  /// from 1e-4 (kleg_bench_mpc --warm-barrier).
  double warm_barrier = 1e-7;
  /// The most iterations a window's solve may take (0: the solver options'
  /// own). A tick that reaches it ends at its iteration limit, counted as a
  /// failed solve: the loop applies its last iterate, and the next window
  /// starts from where it stopped.
  int max_iterations = 0;
  /// The tolerance of a window's solve (0: the solver options' own): a
  /// tick applies one interval of its plan, which needs rows met to a
  /// fraction of a millimetre and of a newton, not to the plan's 1e-6.
  double tolerance = 0.0;
  /// Whether the reach rows of the feet already down at a window's start
  /// take an L1 slack over the rest of their contact run (rigid_body,
  /// elastic_start.h):
  /// a window whose pushed start puts such a foot out of reach then still
  /// has a solution, its slack reported.
  bool elastic_start = true;
};

/// One solve of the window starting at interval `first` of the whole plan.
struct WindowSolve {
  int first = 0;                ///< t_k / Δt
  SolverResult result;
  double setup_seconds = 0.0;   ///< the window's data, its problem (assembled or updated) and the shifted start
  /// CPU seconds of the calling thread over the setup and the solve: on a
  /// shared machine the wall clock also counts the waits for a core.
  double cpu_seconds = 0.0;
  bool assembled = false;       ///< the first window of its shape, not prepared: its problem was assembled
  bool warm = false;            ///< started from a previous solution
  bool warm_multipliers = false;  ///< with its multipliers
  /// The slack its solution gives the reach rows of the feet held from its
  /// start (ReplanSettings::elastic_start), beyond the solve's tolerance.
  StartSlack start_slack;
  /// The problem of the window's shape: later windows of that shape update
  /// its data, its layout stays.
  std::shared_ptr<const PlanningProblem> problem;

  /// The contact set, forces and footholds the solution applies on its
  /// interval `interval` (counted from the window's start). Throws
  /// std::out_of_range for an interval outside the window, and
  /// std::logic_error when the solve left no solution.
  PlantInput inputOn(int interval) const;
  /// The CoM it plans at knot `knot`; throws as inputOn does.
  Eigen::Vector3d comAt(int knot) const;

 private:
  void checkIndex(const char* what, int index, int count) const;
};

/// What a row of a window's problem is wherever the window starts: its
/// block's kind (the name without the phase number) and meaning as a number
/// from `names`, its leg, interval, knot and variable (−1 where none), the
/// last three counted in the window. Made once per problem.
using RowTag = std::array<int, 5>;

/// Where each variable and row of `next` finds its value in `previous`,
/// which starts `shift` intervals earlier (−1: nowhere). It depends on the
/// two shapes only, so a replanner keeps it per pair.
struct ShiftMap {
  std::vector<int> variables;
  std::vector<int> rows;
};

/// The plan's length T − t_0 [s]: the longest horizon.
double planSeconds(const Scenario& plan);
/// H for `settings.horizon` (kDefaultHorizon where empty, cut to the plan).
double horizonOf(const Scenario& plan, const ReplanSettings& settings);
/// Why `horizon` [s] cannot be the window of `plan` (not finite, shorter than
/// one interval, longer than the plan), or "" when it can.
std::string horizonFault(const Scenario& plan, double horizon);

class Replanner {
 public:
  /// `plan` is the whole scenario (its terrain pass off); `options` how each
  /// window is solved, by the solver `options.name`, with the settings'
  /// iteration cap and tolerance where given. Throws std::invalid_argument
  /// for a horizon horizonFault refuses, and for options that then do not
  /// validate (SolverOptions::validate).
  Replanner(std::shared_ptr<const Scenario> plan, const ReplanSettings& settings, const SolverOptions& options);
  ~Replanner();

  /// Solves the window from interval `first` on, starting from `state` with
  /// `stance_feet` (leg → foothold) the feet on the ground. A usable result
  /// becomes the start of the next solve. Throws, naming the argument and
  /// its value, std::out_of_range for a `first` outside the plan's intervals
  /// [t_0/Δt, N − 1], and std::invalid_argument for a state that is not
  /// finite or a stance foot of no leg, of a leg not in contact on interval
  /// `first`, or not finite.
  WindowSolve solve(int first, const BodyState& state, const std::map<int, Eigen::Vector3d>& stance_feet);
  /// Does ahead of the loop what solve() would do first for that window
  /// (the state and feet a prediction, the first plan's): assembles the
  /// window's shape if it is new, has the solver analyse its patterns
  /// (Solver::prepare) and maps the start of the window prepared before it
  /// onto it. A later solve of that shape only updates its data. Throws as
  /// solve() does.
  void prepare(int first, const BodyState& state, const std::map<int, Eigen::Vector3d>& stance_feet);
  /// Forgets the previous solution: the next solve starts cold.
  void reset() { previous_.reset(); }

  /// Whether `leg` is down on interval `interval` of the whole plan.
  bool inContact(int interval, int leg) const;

  const Scenario& plan() const { return *plan_; }
  int windowIntervals() const { return window_intervals_; }
  /// The window shapes met or prepared so far, each assembled once.
  int shapeCount() const { return static_cast<int>(shapes_.size()); }

 private:
  std::shared_ptr<const Scenario> plan_;
  ReplanSettings settings_;
  SolverOptions options_;
  std::unique_ptr<Solver> solver_;
  int window_intervals_ = 0;
  std::optional<WindowSolve> previous_;
  /// A window shape's problem and what the solver keeps of its patterns.
  struct Shape {
    std::shared_ptr<PlanningProblem> problem;
    std::unique_ptr<SolverWorkspace> workspace;
  };
  std::map<std::string, Shape> shapes_;
  /// A window prepared: its first interval and the legs down at its start.
  using PreparedKey = std::pair<int, std::vector<int>>;
  /// A tick's window as PreparedKey compares it, without making one.
  struct TickKey {
    int first;
    const std::map<int, Eigen::Vector3d>* stance_feet;
  };
  /// Orders PreparedKeys and TickKeys together.
  struct PreparedOrder {
    using is_transparent = void;
    bool operator()(const PreparedKey& a, const PreparedKey& b) const { return a < b; }
    bool operator()(const PreparedKey& a, const TickKey& b) const;
    bool operator()(const TickKey& a, const PreparedKey& b) const;
  };
  /// The shape of each window prepared: a tick finds its shape without
  /// working it out.
  std::map<PreparedKey, Shape*, PreparedOrder> prepared_shapes_;
  /// The window prepare() was last given, which the next starts from.
  const PlanningProblem* last_prepared_ = nullptr;
  int last_prepared_first_ = 0;
  std::map<const PlanningProblem*, std::vector<RowTag>> row_tags_;  ///< per shape's problem
  std::map<std::string, int> row_names_;
  std::map<std::tuple<const PlanningProblem*, const PlanningProblem*, int>, ShiftMap> shift_maps_;
  const std::vector<RowTag>& tagsOf(const PlanningProblem& problem);
  void checkArguments(int first, const BodyState& state, const std::map<int, Eigen::Vector3d>& stance_feet) const;
  /// The scenario of the window from interval `first` of the whole plan.
  std::shared_ptr<Scenario> windowOf(int first, const BodyState& state,
                                     const std::map<int, Eigen::Vector3d>& stance_feet) const;
  /// The shape of `window` (of key `key`), assembled and prepared for the
  /// solver if new (`assembled` says so), else updated to its data.
  Shape& shapeOf(const std::string& key, const std::shared_ptr<Scenario>& window, bool& assembled);
  /// The shape of `window`, from `first` with `stance_feet` down, updated to
  /// its data: the one prepared for it, else shapeOf's.
  Shape& tickShape(int first, const std::map<int, Eigen::Vector3d>& stance_feet,
                   const std::shared_ptr<Scenario>& window, bool& assembled);
  const ShiftMap& shiftMapOf(const PlanningProblem& previous, const PlanningProblem& next, int shift);
};

/// The guess for `next` from a solution of `previous`, which starts
/// `next_first − previous_first` intervals earlier: each knot, force and
/// foothold takes the value of the same absolute time, and what the
/// previous window does not reach keeps the guess already in `next`.
Eigen::VectorXd shiftedStart(const PlanningProblem& previous, int previous_first, const Eigen::VectorXd& x,
                             const PlanningProblem& next, int next_first);

/// The start for `next` from a result of `previous` as shiftedStart places
/// it, with the multipliers moved the same way: a row takes the multiplier
/// of the row of the same block kind, meaning, leg and absolute interval
/// or knot (or variable), a bound that of the same variable; the rest
/// starts at 0 for the rows and on the central path z = μ / slack for the
/// bounds, with μ = max(result.barrier, `least_barrier`).
std::vector<RowTag> rowTags(const Problem& problem, std::map<std::string, int>& names);

ShiftMap shiftMap(const PlanningProblem& previous, const std::vector<RowTag>& previous_rows,
                  const PlanningProblem& next, const std::vector<RowTag>& next_rows, int shift);
/// shiftedPoint through a map made before.
StartPoint shiftedPoint(const ShiftMap& map, const SolverResult& result, const Problem& next, double least_barrier);

StartPoint shiftedPoint(const PlanningProblem& previous, int previous_first, const SolverResult& result,
                        const std::vector<RowTag>& previous_rows, const PlanningProblem& next, int next_first,
                        const std::vector<RowTag>& next_rows, double least_barrier);

}  // namespace kleg
