#include "kleg/phases/gait_builder.h"

#include <numeric>
#include <string>

#include "kleg/core/input/limits.h"
#include "kleg/phases/gait_pattern.h"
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

}  // namespace

Gait buildGait(const ConfigNode& node, const Robot& robot, Model model) {
  node.allowOnly({"dt", "phases", "pattern"});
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
      std::shared_ptr<const Phase> phase = PhaseRegistry::instance().create(entry, robot);
      checkIntervalsOf(phase->duration(), dt_node);
      if (phase->intervalCount(gait.dt) < 0)
        entry["duration"].fail("phase " + std::to_string(p) + " (" + phase->type() + "): duration " +
                               std::to_string(phase->duration()) + " s is not a whole multiple of dt = " +
                               std::to_string(gait.dt) + " s");
      const std::string plugin = PhaseRegistry::instance().pluginOf(phase->type());
      if (!plugin.empty()) gait.type_plugins[phase->type()] = plugin;
      gait.phases.push_back(std::move(phase));
    }
    checkContact(gait, robot.legCount(), list);
  } else {
    const ConfigNode pattern = node["pattern"];
    checkPatternSize(pattern, robot.legCount());
    gait.phases = expandGaitPattern(pattern, robot.legCount());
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
  return gait;
}

}  // namespace kleg
