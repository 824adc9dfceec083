#include "kleg/solvers/ipm/kkt_cache.h"

#include <mutex>

namespace kleg {
namespace {

std::mutex kept_mutex;
std::unique_ptr<StagedKkt> kept;

}  // namespace

std::unique_ptr<StagedKkt> borrowStagedKkt(const Problem& problem, const std::vector<char>& fixed) {
  std::unique_ptr<StagedKkt> candidate;
  {
    std::lock_guard<std::mutex> lock(kept_mutex);
    candidate = std::move(kept);
  }
  // Compared outside the lock: the comparison reads every pattern once.
  if (candidate && candidate->madeFor(problem, fixed)) return candidate;
  candidate.reset();
  return std::make_unique<StagedKkt>(problem, fixed);
}

void giveBackStagedKkt(std::unique_ptr<StagedKkt> kkt) {
  std::unique_ptr<StagedKkt> dropped;
  std::lock_guard<std::mutex> lock(kept_mutex);
  dropped = std::move(kept);
  kept = std::move(kkt);
}

}  // namespace kleg
