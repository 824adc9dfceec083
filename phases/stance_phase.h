#pragma once
#include "kleg/core/model/phase.h"

namespace kleg {

/// All K legs on the ground.
class StancePhase : public Phase {
 public:
  using Phase::Phase;
  std::string type() const override { return "stance"; }
  std::vector<int> contactLegs(int leg_count) const override;
};

}  // namespace kleg
