/// The four built-in contact patterns of a phase.
#include <algorithm>
#include <numeric>

#include "kleg/phases/flight_phase.h"
#include "kleg/phases/stance_phase.h"
#include "kleg/phases/support_phase.h"
#include "kleg/phases/swing_phase.h"

namespace kleg {
namespace {

std::string legList(const std::vector<int>& legs) {
  std::string text = "[";
  for (std::size_t i = 0; i < legs.size(); ++i) text += (i ? ", " : "") + std::to_string(legs[i]);
  return text + "]";
}

}  // namespace

std::vector<int> StancePhase::contactLegs(int leg_count) const {
  std::vector<int> legs(static_cast<std::size_t>(leg_count));
  std::iota(legs.begin(), legs.end(), 0);
  return legs;
}

SupportPhase::SupportPhase(double duration, std::vector<int> legs) : Phase(duration), legs_(std::move(legs)) {
  std::sort(legs_.begin(), legs_.end());
  legs_.erase(std::unique(legs_.begin(), legs_.end()), legs_.end());
}

std::vector<int> SupportPhase::contactLegs(int) const { return legs_; }

std::string SupportPhase::describe() const { return Phase::describe() + " legs " + legList(legs_); }

std::vector<int> SwingPhase::contactLegs(int leg_count) const {
  std::vector<int> legs;
  for (int leg = 0; leg < leg_count; ++leg)
    if (leg != leg_) legs.push_back(leg);
  return legs;
}

std::string SwingPhase::describe() const { return Phase::describe() + " leg " + std::to_string(leg_); }

}  // namespace kleg
