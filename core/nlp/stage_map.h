#pragma once
/// The time structure of x, for solvers that exploit it: each variable
/// belongs to one stage (a knot of the grid, with the forces of the interval
/// that starts there), or couples a range of stages (a foothold held over a
/// contact run). The description says nothing of what the variables mean.
/// A variable whose stage nobody knows couples the whole horizon, which is
/// always correct, only slower to exploit.

#include <vector>

namespace kleg {

struct StageSpan {
  int first = 0;  ///< the first stage the variable belongs to
  int last = 0;   ///< the last one; first == last for a stage variable

  bool coupling() const { return last > first; }
};

struct StageMap {
  int stage_count = 1;
  std::vector<StageSpan> spans;  ///< per variable of x

  /// Every variable couples the whole horizon of `stages` stages.
  static StageMap unknown(int variables, int stages = 1) {
    StageMap map;
    map.stage_count = stages;
    map.spans.assign(static_cast<std::size_t>(variables), StageSpan{0, stages - 1});
    return map;
  }
};

}  // namespace kleg
