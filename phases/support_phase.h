#pragma once
#include "kleg/core/model/phase.h"

namespace kleg {

/// k-support: exactly the listed legs on the ground.
class SupportPhase : public Phase {
 public:
  SupportPhase(double duration, std::vector<int> legs);
  std::string type() const override { return "support"; }
  std::vector<int> contactLegs(int leg_count) const override;
  std::string describe() const override;

 private:
  std::vector<int> legs_;  // sorted, unique
};

}  // namespace kleg
