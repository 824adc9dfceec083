#include "kleg/solvers/ipm/kkt_cache.h"

#include <algorithm>

namespace kleg {
namespace {

/// How many analyses a thread keeps, and the memory they may hold: a few
/// Problems solved in turn (a sweep's, a model ladder's) each find theirs.
/// The default trot's analysis holds 1.3 MB, its N = 960 one 10.5 MB.
/// A receding-horizon replanner keeps each window shape's analysis itself
/// (IpmSolver::prepare) and lends it to the solve directly.
constexpr std::size_t kKeptPerThread = 32;
constexpr std::size_t kKeptBytesPerThread = std::size_t{64} << 20;

// One list per thread, the last given back first: solves in parallel threads
// neither wait for nor evict each other's analyses.
thread_local std::vector<std::unique_ptr<StagedKkt>> kept;

}  // namespace

std::unique_ptr<StagedKkt> borrowStagedKkt(const Problem& problem, const std::vector<char>& fixed) {
  const auto match = std::find_if(kept.begin(), kept.end(),
                                  [&](const std::unique_ptr<StagedKkt>& k) { return k->madeFor(problem, fixed); });
  if (match == kept.end()) return std::make_unique<StagedKkt>(problem, fixed);
  std::unique_ptr<StagedKkt> found = std::move(*match);
  kept.erase(match);
  return found;
}

void giveBackStagedKkt(std::unique_ptr<StagedKkt> kkt) {
  kept.insert(kept.begin(), std::move(kkt));
  std::size_t bytes = 0, keep = 0;
  // The newest first, while both bounds hold; the one just given back always stays.
  for (; keep < kept.size() && keep < kKeptPerThread; ++keep) {
    bytes += kept[keep]->bytes();
    if (keep > 0 && bytes > kKeptBytesPerThread) break;
  }
  kept.resize(keep);
}

}  // namespace kleg
