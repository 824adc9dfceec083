#include "kleg/phases/gait_builder.h"

#include "kleg/phases/gait_pattern.h"
#include "kleg/phases/phase_registry.h"

namespace kleg {

Gait buildGait(const ConfigNode& node, const Robot& robot) {
  node.allowOnly({"dt", "phases", "pattern"});
  Gait gait;
  gait.dt = node["dt"].positive();
  if (node.has("phases") == node.has("pattern"))
    node.fail("needs either 'phases' or 'pattern', not both and not neither");

  if (node.has("phases")) {
    const ConfigNode list = node["phases"];
    if (list.size() == 0) list.fail("the gait needs at least one phase");
    for (std::size_t p = 0; p < list.size(); ++p) {
      const ConfigNode entry = list[p];
      std::shared_ptr<const Phase> phase = PhaseRegistry::instance().create(entry, robot);
      if (phase->intervalCount(gait.dt) < 0)
        entry["duration"].fail("phase " + std::to_string(p) + " (" + phase->type() + "): duration " +
                               std::to_string(phase->duration()) + " s is not a whole multiple of dt = " +
                               std::to_string(gait.dt) + " s");
      gait.phases.push_back(std::move(phase));
    }
  } else {
    const ConfigNode pattern = node["pattern"];
    gait.phases = expandGaitPattern(pattern, robot.legCount());
    for (const auto& phase : gait.phases)
      if (phase->intervalCount(gait.dt) < 0)
        pattern.fail("a " + phase->type() + " phase of " + std::to_string(phase->duration()) +
                     " s is not a whole multiple of dt = " + std::to_string(gait.dt) + " s");
  }
  return gait;
}

}  // namespace kleg
