#pragma once
/// The assembler. It takes the phases laid on the time grid and their
/// contact schedule, owns the knot states (c, l, k) and the footholds of the
/// contact runs, collects the blocks every phase contributes into one Problem
/// and, after the phases, adds the foothold regions and the CoM corridor the
/// seed asks for. Blocks refer to variables by indices resolved here, once.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "kleg/core/blocks/height_field.h"
#include "kleg/core/model/contact_schedule.h"
#include "kleg/core/problem/planning_problem.h"
#include "kleg/core/nlp/problem.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/core/model/seed.h"

namespace kleg {

/// The intervals of the whole gait a plan covers: [first, end) of 0..N.
struct Window {
  int first = 0;  ///< t_0/Δt (task.start_time)
  int end = 0;    ///< one past the last: N, or less for a receding window (task.end_time)
  bool reaches_end = true;  ///< end == N: the final conditions apply
};

/// The scenario's window on its gait's grid.
Window planWindow(const Scenario& scenario);
/// The spans of the window, clipped to it and counted from its first interval;
/// phases wholly outside it are left out.
std::vector<PhaseSpan> windowSpans(const std::vector<PhaseSpan>& spans, const Window& window);

/// The seed without a terrain pass: the minimum-jerk straight line.
Seed straightLineSeed(const Scenario& scenario);

/// The reference of the window's knots and intervals at absolute time
/// (com, lin_mom, yaw, ang_mom, orientation, external_force), along `path`;
/// the footholds are the contact schedule's and left empty.
KnotReference sampleReference(const Scenario& scenario, const Window& window, const ReferencePath& path);
/// S_d of every contact run of a window's `schedule`: where the whole
/// plan's run (in `full`) wants the foot, or the stance foot given for a run
/// that starts the window.
std::vector<Eigen::Vector3d> windowFootholds(const Scenario& scenario, const ContactSchedule& full,
                                             const ContactSchedule& schedule, const ReferencePath& path,
                                             const Window& window);

/// Variables and the values a boundary condition fixes them to.
struct FixedValues {
  std::vector<int> indices;
  std::vector<double> values;
  void add(int index, double value) {
    indices.push_back(index);
    values.push_back(value);
  }
};
/// The "initial state" rows: c_0, l_0, k_0, θ_0 as the layout has them.
FixedValues startValues(const Scenario& scenario, const Layout& layout);
/// The "stance feet" rows: x and y of the footholds of task.stance_feet in contact at the start.
FixedValues stanceValues(const Scenario& scenario, const Layout& layout);

/// robot.swing: optimized, what an air run of the layout starts from.
struct SwingStart {
  Eigen::VectorXd initial;                   ///< P at its variable knots, 3 per knot (the terrain pass's swingGuess)
  std::shared_ptr<const HeightField> field;  ///< h̄, the swing terrain its clearance rows measure P against
};
/// One per layout.air_runs, between the reference footholds around each run
/// (a receding window's own): what assembly and a window update both use.
std::vector<SwingStart> swingStarts(const Scenario& scenario, const Layout& layout, const KnotReference& reference,
                                    const Seed& seed);
/// Whether h̄ depends on where the swings are (not on flat ground, where h̄ is h).
bool swingTerrainIsLocal(const Scenario& scenario);

class ProblemBuilder {
 public:
  /// `spans` and `schedule` are the scenario's phases on the grid
  /// (phaseSpans) and the schedule built from them; the seed's per-run data
  /// follows schedule->runs().
  ProblemBuilder(std::shared_ptr<const Scenario> scenario, std::vector<PhaseSpan> spans,
                 std::shared_ptr<const ContactSchedule> schedule, const Seed& seed);

  // The context a phase builds on.
  const Scenario& scenario() const { return *scenario_; }
  const Layout& layout() const { return layout_; }
  const KnotReference& reference() const { return reference_; }

  // Adding blocks.
  /// Appends a variable block (unbounded if no bounds are given) of
  /// elements of `element_size` entries (0: one element); returns its offset.
  int addVariables(const std::string& name, const Eigen::VectorXd& initial, int element_size = 0);
  int addVariables(const std::string& name, const Eigen::VectorXd& initial, const Eigen::VectorXd& lower,
                   const Eigen::VectorXd& upper, int element_size = 0);
  /// Records where F_λ,i lives; every leg in contact on an interval needs one.
  void setForceIndex(int interval, int leg, int index);
  void addConstraint(std::unique_ptr<ConstraintBlock> block);
  void addCost(QuadraticCost cost);

  /// Runs the phases, adds the seed's foothold regions and corridor and
  /// returns the assembled problem.
  static PlanningProblem assemble(std::shared_ptr<const Scenario> scenario, std::vector<PhaseSpan> spans,
                                  std::shared_ptr<const ContactSchedule> schedule, const Seed& seed);

 private:
  void addStates();
  /// gait.optimize_durations: d_p per phase within its bounds, Σ d_p = T.
  void addDurations();
  void addFootholds(const Seed& seed);
  /// robot.swing: optimized: P_λ,j of every air run, from the terrain
  /// pass's swingGuess, and the run's swing terrain h̄ for its clearance rows.
  void addSwings(const Seed& seed);
  /// Their reach box, clearance and smoothness, after the phases.
  void addSwingBlocks();
  void addFootholdRegions(const Seed& seed);
  /// On a stones terrain: each foothold planner.stone_margin inside its stone.
  void addStoneRegions(const Seed& seed);
  void addCorridor(const Seed& seed);
  void addBoundaryConditions();
  /// task.elastic_start, where the orientation is a variable: the L1 slacks
  /// of the reach rows of the feet held from the start over their first
  /// contact run (elastic_start.h).
  void addStartSlacks();
  void addMomentumCost();
  /// rigid_body: eq (8) over the horizon and the orientation tracking term.
  void addOrientation();
  PlanningProblem finish();

  std::shared_ptr<const Scenario> scenario_;
  Layout layout_;
  KnotReference reference_;
  std::vector<VariableBlock> variables_;
  std::vector<std::unique_ptr<ConstraintBlock>> constraints_;
  std::vector<QuadraticCost> costs_;
  std::vector<std::shared_ptr<const HeightField>> swing_fields_;  ///< per air run: h̄ (addSwings)
  int variable_count_ = 0;
  int contributing_phase_ = -1;  ///< the phase adding blocks now, −1 outside the phases
};

}  // namespace kleg
