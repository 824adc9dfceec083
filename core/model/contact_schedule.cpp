#include "kleg/core/model/contact_schedule.h"

namespace kleg {

ContactSchedule::ContactSchedule(const std::vector<PhaseSpan>& spans, int leg_count, int interval_count)
    : leg_count_(leg_count),
      interval_count_(interval_count),
      run_at_(static_cast<std::size_t>(leg_count * interval_count), -1) {
  std::vector<char> down(run_at_.size(), 0);
  for (const PhaseSpan& span : spans)
    for (int i = span.first_interval; i < span.end_interval; ++i)
      for (int leg : span.legs) down[static_cast<std::size_t>(i * leg_count + leg)] = 1;
  for (int leg = 0; leg < leg_count; ++leg) {
    for (int i = 0; i < interval_count; ++i) {
      if (!down[static_cast<std::size_t>(i * leg_count + leg)]) continue;
      const bool continues = i > 0 && down[static_cast<std::size_t>((i - 1) * leg_count + leg)];
      if (!continues) runs_.push_back({leg, i, i});
      runs_.back().last = i;
      run_at_[static_cast<std::size_t>(i * leg_count + leg)] = static_cast<int>(runs_.size()) - 1;
    }
  }
}

std::vector<int> ContactSchedule::legsInContact(int interval) const {
  std::vector<int> legs;
  legs.reserve(static_cast<std::size_t>(leg_count_));
  for (int leg = 0; leg < leg_count_; ++leg)
    if (inContact(interval, leg)) legs.push_back(leg);
  return legs;
}

std::vector<PhaseSpan> phaseSpans(const std::vector<std::shared_ptr<const Phase>>& phases, double dt,
                                  int leg_count) {
  std::vector<PhaseSpan> spans;
  int interval = 0;
  for (std::size_t p = 0; p < phases.size(); ++p) {
    PhaseSpan span;
    span.index = static_cast<int>(p);
    span.first_interval = interval;
    interval += phases[p]->intervalCount(dt);
    span.end_interval = interval;
    span.legs = phases[p]->contactLegs(leg_count);
    spans.push_back(span);
  }
  return spans;
}

}  // namespace kleg
