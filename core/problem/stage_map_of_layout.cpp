#include "kleg/core/problem/stage_map_of_layout.h"

#include <algorithm>

namespace kleg {

StageMap stageMapOf(const Layout& layout, int variable_count) {
  const int stages = layout.knot_count;
  StageMap map = StageMap::unknown(variable_count, stages);
  const auto place = [&](int index, int size, int first, int last) {
    if (index < 0) return;
    for (int a = 0; a < size && index + a < variable_count; ++a)
      map.spans[static_cast<std::size_t>(index + a)] = StageSpan{first, last};
  };
  // A state a model leaves out has a negative offset in the layout.
  for (int i = 0; i < layout.knot_count; ++i) {
    if (layout.com >= 0) place(layout.comIndex(i), 3, i, i);
    if (layout.lin_mom >= 0) place(layout.linMomIndex(i), 3, i, i);
    if (layout.ang_mom >= 0) place(layout.angMomIndex(i), 3, i, i);
    if (layout.orientation >= 0) place(layout.orientationIndex(i), 3, i, i);
  }
  for (int i = 0; i < layout.interval_count; ++i)
    for (int leg = 0; leg < layout.leg_count; ++leg)
      if (layout.schedule->inContact(i, leg)) place(layout.forceIndex(i, leg), 3, i, i);
  // An optimized swing's P_λ,j is a state of knot j.
  for (int i = 0; i < layout.knot_count; ++i)
    for (int leg = 0; leg < layout.leg_count; ++leg) place(layout.swingIndex(i, leg), 3, i, i);
  // d_p sets the step of every interval of its phase: it couples the knots
  // from the phase's first to its last, as a foothold couples its run. The
  // row Σ d_p = T joins them all; it is one row, so it widens the fronts by
  // at most the number of phases.
  if (layout.hasDurations())
    for (std::size_t p = 0; p < layout.spans.size(); ++p)
      place(layout.duration + static_cast<int>(p), 1, layout.spans[p].first_interval,
            std::min(layout.spans[p].end_interval, stages - 1));
  // A held foot's reach row on interval i measures S from knot i: its
  // slacks are states of knot i.
  for (const StartSlackIndex& pair : layout.start_slacks) {
    place(pair.plus, 1, pair.interval, pair.interval);
    place(pair.minus, 1, pair.interval, pair.interval);
  }
  const auto& runs = layout.schedule->runs();
  for (std::size_t r = 0; r < runs.size() && r < layout.foothold.size(); ++r)
    place(layout.foothold[r], 3, runs[r].first, std::min(runs[r].last + 1, stages - 1));
  return map;
}

}  // namespace kleg
