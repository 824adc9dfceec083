#include "kleg/solvers/ipm/kkt_cache.h"

namespace kleg {
namespace {

// One per thread: solves in parallel threads neither wait for nor evict
// each other's analysis.
thread_local std::unique_ptr<StagedKkt> kept;

}  // namespace

std::unique_ptr<StagedKkt> borrowStagedKkt(const Problem& problem, const std::vector<char>& fixed) {
  std::unique_ptr<StagedKkt> candidate = std::move(kept);
  if (candidate && candidate->madeFor(problem, fixed)) return candidate;
  candidate.reset();
  return std::make_unique<StagedKkt>(problem, fixed);
}

void giveBackStagedKkt(std::unique_ptr<StagedKkt> kkt) { kept = std::move(kkt); }

}  // namespace kleg
