#pragma once
/// An assembled plan request: the scenario, where every quantity lives in x,
/// the reference it tracks, and the NLP itself.

#include <memory>
#include <optional>
#include <vector>

#include "kleg/core/model/knot_reference.h"
#include "kleg/core/model/layout.h"
#include "kleg/core/model/seed.h"
#include "kleg/core/nlp/problem.h"
#include "kleg/core/scenario/scenario.h"

namespace kleg {

struct PlanningProblem {
  std::shared_ptr<const Scenario> scenario;
  Layout layout;
  KnotReference reference;
  Problem problem;
  std::optional<TerrainPassSummary> terrain_pass;  ///< when the terrain pass ran
};

/// Assembles the problem; with no seed given, the straight-line seed.
PlanningProblem assemble(std::shared_ptr<const Scenario> scenario);
/// The scenario's problem under each of `models` in turn, from one terrain
/// pass and one contact schedule, so that their variables correspond.
std::vector<PlanningProblem> assembleModels(std::shared_ptr<const Scenario> scenario,
                                            const std::vector<Model>& models);

}  // namespace kleg
