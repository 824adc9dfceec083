#pragma once
#include "kleg/core/model/phase.h"

namespace kleg {

/// One leg in the air, every other leg on the ground.
class SwingPhase : public Phase {
 public:
  SwingPhase(double duration, int leg) : Phase(duration), leg_(leg) {}
  std::string type() const override { return "swing"; }
  std::vector<int> contactLegs(int leg_count) const override;
  std::string describe() const override;

 private:
  int leg_;
};

}  // namespace kleg
