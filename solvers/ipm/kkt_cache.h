#pragma once
/// The analysis of a StagedKkt (its fronts, destinations and storage) kept
/// from one solve for the next: a Problem solved again, or another Problem
/// with the same patterns — a receding-horizon replanner's next window —
/// skips the analysis and reuses the fronts' memory. Each thread keeps the
/// StagedKkts given back last in it, at most 32 and 64 MB of them
/// (StagedKkt::bytes); a solve that finds none made for its patterns (or
/// the one that is taken) analyses its own. A replanner keeps each window
/// shape's analysis itself (IpmSolver::prepare) and lends it to that
/// shape's solves, past this cache.

#include <memory>
#include <vector>

#include "kleg/solvers/ipm/staged_kkt.h"

namespace kleg {

/// The kept StagedKkt if it was made for the patterns, stages and fixed
/// variables of `problem`, else a new one.
std::unique_ptr<StagedKkt> borrowStagedKkt(const Problem& problem, const std::vector<char>& fixed);

/// Keeps `kkt` for a later borrowStagedKkt of this thread, dropping the one
/// given back longest ago when the thread keeps its most.
void giveBackStagedKkt(std::unique_ptr<StagedKkt> kkt);

}  // namespace kleg
