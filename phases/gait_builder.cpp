#include "kleg/phases/gait_builder.h"

#include <cstdio>
#include <string>

#include "kleg/phases/gait_pattern.h"
#include "kleg/phases/phase_registry.h"

namespace kleg {
namespace {

/// The largest horizon kleg assembles, N = T/Δt intervals: what Ipopt solves
/// well within a minute on a 2-core machine (the trot at dt 0.02 with more
/// cycles: 10 020 intervals in 14 s, 16 000 in 34 s, 20 020 in 67 s; the
/// solve grows as N^2.3). A larger horizon could not finish in a time limit
/// a user waits for, and is most likely a typo in dt or a duration.
constexpr long long kMaxIntervals = 16000;
/// The largest decision vector, 9(N + 1) for c, l, k plus 3 per leg in
/// contact per interval for the forces: the trot's at kMaxIntervals, so that
/// more legs mean a shorter horizon rather than a longer solve.
constexpr long long kMaxVariables = 250000;

std::string limitText(long long limit) { return std::to_string(limit); }

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g s", seconds);
  return text;
}

/// duration/dt as a count that fits an int, or the InputError on gait.dt.
void checkIntervalsOf(double duration, const ConfigNode& dt_node) {
  const double ratio = duration / dt_node.asNumber();
  if (!(ratio <= static_cast<double>(kMaxIntervals)))
    dt_node.fail("a phase of " + secondsText(duration) + " at this dt has more than " +
                 limitText(kMaxIntervals) + " intervals, the largest horizon kleg assembles");
}

/// The whole gait: N and the variable count within the limits.
void checkSize(const Gait& gait, int leg_count, const ConfigNode& dt_node) {
  long long intervals = 0;
  long long force_variables = 0;
  for (const auto& phase : gait.phases) {
    const long long n = phase->intervalCount(gait.dt);
    intervals += n;
    force_variables += 3 * n * static_cast<long long>(phase->contactLegs(leg_count).size());
  }
  if (intervals > kMaxIntervals)
    dt_node.fail("the gait has " + std::to_string(intervals) + " intervals of dt; at most " +
                 limitText(kMaxIntervals) + " are assembled");
  const long long variables = 9 * (intervals + 1) + force_variables;
  if (variables > kMaxVariables)
    dt_node.fail("the gait needs " + std::to_string(variables) + " variables at this dt; at most " +
                 limitText(kMaxVariables) + " are assembled");
}

/// Each cycle of a pattern has at least one phase of at least one interval
/// (a wave: one per leg), so more cycles than that cannot fit the horizon
/// limit; refusing them here keeps the expansion from allocating them.
void checkCycles(const ConfigNode& pattern, int leg_count) {
  if (!pattern.isMap() || !pattern.has("cycles")) return;
  const ConfigNode cycles = pattern["cycles"];
  const long long count = cycles.asInteger();
  const bool wave = pattern.has("type") && pattern["type"].isScalar() && pattern["type"].asText() == "wave";
  const long long per_cycle = wave ? leg_count : 1;
  if (count * per_cycle > kMaxIntervals)
    cycles.fail(std::to_string(count) + " cycles exceed the " + limitText(kMaxIntervals) +
                " intervals kleg assembles");
}

}  // namespace

Gait buildGait(const ConfigNode& node, const Robot& robot) {
  node.allowOnly({"dt", "phases", "pattern"});
  Gait gait;
  const ConfigNode dt_node = node["dt"];
  gait.dt = dt_node.positive();
  if (node.has("phases") == node.has("pattern"))
    node.fail("needs either 'phases' or 'pattern', not both and not neither");

  if (node.has("phases")) {
    const ConfigNode list = node["phases"];
    if (list.size() == 0) list.fail("the gait needs at least one phase");
    for (std::size_t p = 0; p < list.size(); ++p) {
      const ConfigNode entry = list[p];
      std::shared_ptr<const Phase> phase = PhaseRegistry::instance().create(entry, robot);
      checkIntervalsOf(phase->duration(), dt_node);
      if (phase->intervalCount(gait.dt) < 0)
        entry["duration"].fail("phase " + std::to_string(p) + " (" + phase->type() + "): duration " +
                               std::to_string(phase->duration()) + " s is not a whole multiple of dt = " +
                               std::to_string(gait.dt) + " s");
      gait.phases.push_back(std::move(phase));
    }
  } else {
    const ConfigNode pattern = node["pattern"];
    checkCycles(pattern, robot.legCount());
    gait.phases = expandGaitPattern(pattern, robot.legCount());
    const std::string type = pattern["type"].asText();
    // Every phase of a pattern lasts one of its duration keys (or the
    // default settle), so an off-grid phase is blamed on that key.
    for (const char* key : {"swing", "stance", "settle"}) {
      if (!pattern.has(key)) continue;
      const double duration = pattern[key].asNumber();
      if (duration > 0.0 && wholeIntervals(duration, gait.dt) < 0)
        pattern[key].fail("the " + type + " pattern's " + key + " of " + secondsText(duration) +
                          " is not a whole multiple of dt = " + secondsText(gait.dt));
    }
    for (const auto& phase : gait.phases) {
      checkIntervalsOf(phase->duration(), dt_node);
      if (phase->intervalCount(gait.dt) < 0)
        pattern.fail("the " + type + " pattern makes a " + phase->type() + " phase of " +
                     secondsText(phase->duration()) + ", not a whole multiple of dt = " + secondsText(gait.dt) +
                     (pattern.has("settle") ? "" : " (settle not given: the default applies)"));
    }
  }
  checkSize(gait, robot.legCount(), dt_node);
  return gait;
}

}  // namespace kleg
