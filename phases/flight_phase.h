#pragma once
#include "kleg/core/model/phase.h"

namespace kleg {

/// No leg on the ground: the CoM is ballistic and k is conserved.
class FlightPhase : public Phase {
 public:
  using Phase::Phase;
  std::string type() const override { return "flight"; }
  std::vector<int> contactLegs(int) const override { return {}; }
};

}  // namespace kleg
