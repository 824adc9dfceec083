#include "kleg/phases/gait_builder.h"

#include <initializer_list>
#include <numeric>
#include <optional>
#include <string>

#include "kleg/core/input/limits.h"
#include "kleg/phases/gait_pattern.h"
#include "kleg/phases/pattern_geometry.h"
#include "kleg/phases/phase_registry.h"

namespace kleg {
namespace {

using limits::kIntervals;
using limits::kPhases;
using limits::kVariables;

std::string limitText(long long limit) { return std::to_string(limit); }

/// duration/dt as a count that fits an int, or the InputError on gait.dt.
void checkIntervalsOf(double duration, const ConfigNode& dt_node) {
  const double ratio = duration / dt_node.asNumber();
  if (!(ratio <= static_cast<double>(kIntervals)))
    dt_node.fail("a phase of " + quantityText(duration, "s") + " at this dt has more than " +
                 limitText(kIntervals) + " intervals, the largest horizon kleg assembles");
}

/// The whole gait: N and the variable count within the limits.
void checkSize(const Gait& gait, int leg_count, Model model, const ConfigNode& dt_node) {
  long long intervals = 0;
  long long force_variables = 0;
  for (const auto& phase : gait.phases) {
    const long long n = phase->intervalCount(gait.dt);
    intervals += n;
    force_variables += 3 * n * static_cast<long long>(phase->contactLegs(leg_count).size());
  }
  if (intervals > kIntervals)
    dt_node.fail("the gait has " + std::to_string(intervals) + " intervals of dt; at most " +
                 limitText(kIntervals) + " are assembled");
  const long long variables = knotStateSize(model) * (intervals + 1) + force_variables;
  if (variables > kVariables)
    dt_node.fail("the gait needs " + std::to_string(variables) + " variables at this dt; at most " +
                 limitText(kVariables) + " are assembled");
}

/// A pattern makes a settle at each end and, per cycle, each step followed
/// by its stance: counted here, so that too many phases are refused before
/// the expansion allocates them.
void checkPatternSize(const ConfigNode& pattern, int leg_count) {
  if (!pattern.isMap() || !pattern.has("cycles") || !pattern.has("type") || !pattern["type"].isScalar()) return;
  const ConfigNode cycles = pattern["cycles"];
  const long long count = cycles.asInteger();
  const long long steps = static_cast<long long>(stepsPerCycle(pattern["type"].asText(), leg_count));
  const bool stance = pattern.has("stance") && pattern["stance"].isScalar() && pattern["stance"].asNumber() > 0.0;
  const long long phases = 2 + count * steps * (stance ? 2 : 1);
  if (phases > kPhases)
    cycles.fail(std::to_string(count) + " cycles make " + std::to_string(phases) + " phases; at most " +
                limitText(kPhases) + " are accepted");
}

/// A gait that never touches the ground has nothing to push off with.
void checkContact(const Gait& gait, int leg_count, const ConfigNode& node) {
  for (const auto& phase : gait.phases)
    if (!phase->contactLegs(leg_count).empty()) return;
  node.fail("no phase has a leg on the ground, so nothing could move the robot (add a stance phase)");
}

/// The keys of a phase entry that bound its duration; the gait reads them,
/// the phase type never sees them.
constexpr std::initializer_list<const char*> kBoundKeys = {"min_duration", "max_duration"};

/// A bound of a phase's duration and the key that set it (none for a default).
struct Bound {
  double value = 0.0;
  std::optional<ConfigNode> key;
};

/// gait.optimize_durations: per phase, min ≤ d_p ≤ max with the phase's own
/// min_duration / max_duration first, then the gait-wide min / max, then
/// d_p⁰/2 and 2 d_p⁰. The written duration must lie within them.
std::vector<DurationBounds> durationBounds(const Gait& gait, const ConfigNode& settings,
                                           const std::vector<std::optional<ConfigNode>>& entries) {
  settings.allowOnly({"min", "max"});
  const auto gaitWide = [&](const char* name) -> std::optional<ConfigNode> {
    if (!settings.has(name)) return std::nullopt;
    return settings[name];
  };
  std::vector<DurationBounds> bounds;
  for (std::size_t p = 0; p < gait.phases.size(); ++p) {
    const double written = gait.phases[p]->duration();
    const auto pick = [&](const char* own, const char* wide, double fallback) {
      Bound bound{fallback, std::nullopt};
      if (p < entries.size() && entries[p] && entries[p]->has(own)) bound.key = (*entries[p])[own];
      else bound.key = gaitWide(wide);
      if (bound.key) bound.value = bound.key->positive();
      return bound;
    };
    const Bound low = pick("min_duration", "min", 0.5 * written);
    const Bound high = pick("max_duration", "max", 2.0 * written);
    const std::string phase = "phase " + std::to_string(p) + " (" + gait.phases[p]->type() + ", written " +
                              quantityText(written, "s") + ")";
    if (low.value > high.value)
      (low.key ? *low.key : *high.key)
          .fail(phase + ": the least duration " + quantityText(low.value, "s") + " exceeds the greatest " +
                quantityText(high.value, "s"));
    if (written < low.value) low.key->fail(phase + ": the written duration is below this least duration of " +
                                           quantityText(low.value, "s"));
    if (written > high.value) high.key->fail(phase + ": the written duration is above this greatest duration of " +
                                             quantityText(high.value, "s"));
    bounds.push_back({low.value, high.value});
  }
  return bounds;
}

}  // namespace

Gait buildGait(const ConfigNode& node, const Robot& robot, Model model) {
  node.allowOnly({"dt", "phases", "pattern", "optimize_durations"});
  const bool optimize = node.has("optimize_durations");
  // The explicit entries, for the bounds a phase sets itself.
  std::vector<std::optional<ConfigNode>> entries;
  Gait gait;
  const ConfigNode dt_node = node["dt"];
  gait.dt = dt_node.positive();
  if (node.has("phases") == node.has("pattern"))
    node.fail("needs either 'phases' or 'pattern', not both and not neither");

  if (node.has("phases")) {
    const ConfigNode list = node["phases"];
    if (list.size() == 0) list.fail("the gait needs at least one phase");
    if (list.size() > static_cast<std::size_t>(kPhases))
      list.fail("has " + std::to_string(list.size()) + " phases; at most " + limitText(kPhases) + " are accepted");
    for (std::size_t p = 0; p < list.size(); ++p) {
      const ConfigNode entry = list[p];
      for (const char* key : kBoundKeys)
        if (!optimize && entry.has(key)) entry[key].fail("bounds a phase's duration only with gait.optimize_durations");
      entries.emplace_back(entry);
      std::shared_ptr<const Phase> phase = PhaseRegistry::instance().create(entry.without(kBoundKeys), robot);
      checkIntervalsOf(phase->duration(), dt_node);
      if (phase->intervalCount(gait.dt) < 0)
        entry["duration"].fail("phase " + std::to_string(p) + " (" + phase->type() + "): duration " +
                               quantityText(phase->duration(), "s") + " is not a whole multiple of dt = " +
                               quantityText(gait.dt, "s"));
      const std::string plugin = PhaseRegistry::instance().pluginOf(phase->type());
      if (!plugin.empty()) gait.type_plugins[phase->type()] = plugin;
      gait.phases.push_back(std::move(phase));
    }
    checkContact(gait, robot.legCount(), list);
  } else {
    const ConfigNode pattern = node["pattern"];
    checkPatternSize(pattern, robot.legCount());
    gait.phases = expandGaitPattern(pattern, robot.legCount());
    checkPatternGeometry(pattern, gait.phases, robot);
    const std::string type = pattern["type"].asText();
    // Every phase of a pattern lasts one of its duration keys (or the
    // default settle), so an off-grid phase is blamed on that key.
    for (const char* key : {"swing", "stance", "settle"}) {
      if (!pattern.has(key)) continue;
      const double duration = pattern[key].asNumber();
      if (duration > 0.0 && wholeIntervals(duration, gait.dt) < 0)
        pattern[key].fail("the " + type + " pattern's " + key + " of " + quantityText(duration, "s") +
                          " is not a whole multiple of dt = " + quantityText(gait.dt, "s"));
    }
    for (const auto& phase : gait.phases) {
      checkIntervalsOf(phase->duration(), dt_node);
      if (phase->intervalCount(gait.dt) < 0)
        pattern.fail("the " + type + " pattern makes a " + phase->type() + " phase of " +
                     quantityText(phase->duration(), "s") + ", not a whole multiple of dt = " +
                     quantityText(gait.dt, "s") +
                     (pattern.has("settle") ? "" : " (settle not given: the default applies)"));
    }
    checkContact(gait, robot.legCount(), pattern);
  }
  checkSize(gait, robot.legCount(), model, dt_node);
  if (optimize) gait.duration_bounds = durationBounds(gait, node["optimize_durations"], entries);
  return gait;
}

}  // namespace kleg
