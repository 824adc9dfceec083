#include "kleg/solvers/ipm/kkt_cache.h"

#include <algorithm>

namespace kleg {
namespace {

/// How many analyses a thread keeps: a receding-horizon window takes a
/// handful of shapes in turn (a trot's windows repeat every gait cycle, 20
/// ticks at Δt = 0.02 s), each of which would otherwise be analysed again.
constexpr std::size_t kKeptPerThread = 32;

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
  if (kept.size() > kKeptPerThread) kept.pop_back();
}

std::unique_ptr<StagedKkt> takeBackLastStagedKkt() {
  if (kept.empty()) return nullptr;
  std::unique_ptr<StagedKkt> last = std::move(kept.front());
  kept.erase(kept.begin());
  return last;
}

}  // namespace kleg
