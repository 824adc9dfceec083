#pragma once
/// The analysis of a StagedKkt's patterns into the layout of its fronts.
/// Each row and Hessian entry is assembled in the front of the first stage
/// it touches. Front s pivots on the variables of stage s and on the
/// coupling variables (footholds) that no later stage touches; it hands to
/// front s + 1 the variables of stage s + 1 it touches and the coupling
/// variables still in use. A row or Hessian entry that joins stages
/// further apart than neighbours makes its variables of the earlier stages
/// coupling variables, and a variable with no stage couples every stage it
/// touches, so that the chain is exact for any problem.

#include <vector>

#include "kleg/core/nlp/problem.h"
#include "kleg/solvers/ipm/front_layout.h"

namespace kleg {

/// The fronts of `problem`'s stages; variables with fixed[j] stay out.
FrontLayout analyseStages(const Problem& problem, const std::vector<char>& fixed);

}  // namespace kleg
