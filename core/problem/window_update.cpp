#include "kleg/core/problem/window_update.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "kleg/core/blocks/tracking_costs.h"
#include "kleg/core/model/phase.h"
#include "kleg/core/problem/problem_builder.h"
#include "kleg/core/problem/swing_multipliers.h"
#include "kleg/core/model/seed.h"

namespace kleg {
namespace {

std::vector<PhaseSpan> spansOf(const Scenario& s, const Window& window) {
  return windowSpans(phaseSpans(s.gait.phases, s.gait.dt, s.robot.legCount()), window);
}

Eigen::VectorXd toVector(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

void setFixedValues(Problem& problem, const std::string& block, const FixedValues& fixed) {
  const auto& blocks = problem.constraintBlocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b]->name() != block) continue;
    const Eigen::VectorXd values = toVector(fixed.values);
    problem.setConstraintBounds(b, values, values);
    return;
  }
  if (!fixed.indices.empty()) throw std::logic_error("the window has no block '" + block + "' to update");
}

}  // namespace

std::string windowShape(const Scenario& s) {
  const Window window = planWindow(s);
  std::ostringstream key;
  key.precision(17);
  key << static_cast<int>(s.model) << ' ' << window.end - window.first << ' ' << window.reaches_end << '|';
  const std::vector<PhaseSpan> spans = spansOf(s, window);
  for (const PhaseSpan& span : spans) {
    key << s.gait.phases[static_cast<std::size_t>(span.index)]->describe() << ' ' << span.first_interval << ' '
        << span.end_interval;
    for (int leg : span.legs) key << ' ' << leg;
    key << '|';
  }
  for (const auto& [leg, foot] : s.task.stance_feet)
    for (const PhaseSpan& span : spans)
      if (span.first_interval == 0)
        for (int down : span.legs)
          if (down == leg) key << 's' << leg;
  if (s.task.elastic_start) key << " elastic";
  key << '|';
  const KnotReference reference = sampleReference(s, window, *straightLineSeed(s).path);
  if (s.model != Model::rigid_body)
    for (double yaw : reference.yaw) key << yaw << ' ';
  key << '|';
  for (const Eigen::Vector3d& force : reference.external_force)
    if (!force.isZero(0.0)) key << &force - reference.external_force.data() << ':' << force.transpose() << ' ';
  // Optimized swings off flat ground: each run's h̄ is built around the
  // window's own footholds, so a window is a shape of its own.
  if (s.robot.optimizesSwings() && swingTerrainIsLocal(s)) key << "|swing terrain from " << window.first;
  return key.str();
}

void updateWindow(PlanningProblem& pp, std::shared_ptr<const Scenario> window) {
  if (windowShape(*window) != windowShape(*pp.scenario)) throw std::logic_error("updateWindow: a window of another shape");
  updateSameShapeWindow(pp, std::move(window));
}

void updateSameShapeWindow(PlanningProblem& pp, std::shared_ptr<const Scenario> window) {
  const Scenario& s = *window;
  const Layout& L = pp.layout;
  const Window w = planWindow(s);
  const int K = s.robot.legCount();
  const auto full = std::make_shared<const ContactSchedule>(phaseSpans(s.gait.phases, s.gait.dt, K), K,
                                                            s.gait.intervalCount());
  const Seed seed = straightLineSeed(s);
  KnotReference reference = sampleReference(s, w, *seed.path);
  reference.footholds = windowFootholds(s, *full, *L.schedule, *seed.path, w);

  Problem& problem = pp.problem;
  setFixedValues(problem, "initial state", startValues(s, L));
  setFixedValues(problem, "stance feet", stanceValues(s, L));

  // The costs in the order the assembler adds them: the momenta, then per
  // phase with legs down its force and foothold terms, the orientation last.
  auto span = L.spans.begin();
  const auto& costs = problem.costBlocks();
  for (std::size_t c = 0; c < costs.size(); ++c) {
    switch (costs[c].term) {
      case CostTerm::kLinearMomentum: problem.setCostTargets(c, linearMomentumCost(L, reference).targets); break;
      case CostTerm::kAngularMomentum:
        problem.setCostTargets(c, angularMomentumCost(L, reference, s.weights.k).targets);
        break;
      case CostTerm::kOrientation:
        problem.setCostTargets(c, orientationCost(L, reference, s.weights.theta).targets);
        break;
      case CostTerm::kFoothold:
        while (span != L.spans.end() && span->legs.empty()) ++span;
        if (span == L.spans.end()) throw std::logic_error("updateWindow: a foothold cost without its phase");
        problem.setCostTargets(c, footholdCost(L, reference, *span++, s.weights.S).targets);
        break;
      default: break;  // no reference in it
    }
  }

  // The guess assemble() starts from: the reference, the footholds it
  // wants, the weight shared by the feet down, no angular momentum.
  Eigen::VectorXd guess = problem.initialGuess();
  for (int i = 0; i < L.knot_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    guess.segment<3>(L.comIndex(i)) = reference.com[k];
    guess.segment<3>(L.linMomIndex(i)) = reference.lin_mom[k];
    if (L.hasAngularMomentum()) guess.segment<3>(L.angMomIndex(i)).setZero();
    if (L.hasOrientation()) guess.segment<3>(L.orientationIndex(i)) = reference.orientation[k];
  }
  for (std::size_t r = 0; r < L.foothold.size(); ++r) guess.segment<3>(L.foothold[r]) = reference.footholds[r];
  for (const PhaseSpan& phase : L.spans) {
    if (phase.legs.empty()) continue;
    const double share = s.robot.mass * s.environment.gravity / static_cast<double>(phase.legs.size());
    for (int i = phase.first_interval; i < phase.end_interval; ++i)
      for (int leg : phase.legs) guess.segment<3>(L.forceIndex(i, leg)) = Eigen::Vector3d(0.0, 0.0, share);
  }
  // Optimized swings: the straight guesses between the window's footholds.
  const std::vector<SwingStart> swings = swingStarts(s, L, reference, seed);
  for (std::size_t r = 0; r < swings.size(); ++r)
    if (L.air_runs[r].hasVariables())
      guess.segment(L.swingIndex(L.air_runs[r].firstVariableKnot(), L.air_runs[r].leg), swings[r].initial.size()) =
          swings[r].initial;
  problem.setInitialGuess(guess);
  problem.setInitialMultipliers(swingMultipliers(problem, L));
  pp.reference = std::move(reference);
  pp.scenario = std::move(window);
}

}  // namespace kleg
