#include "kleg/phases/scenario_loader.h"

#include "kleg/core/scenario/pre_checks.h"
#include "kleg/phases/gait_builder.h"

namespace kleg {

Scenario loadScenario(const ConfigNode& root) {
  Scenario scenario = parseScenario(root);
  for (std::size_t i = 0; i < scenario.plugins.size(); ++i) loadPhasePlugin(scenario.plugins[i], root["plugins"][i]);
  scenario.gait = buildGait(root["gait"], scenario.robot, scenario.model);
  runPreChecks(scenario);
  return scenario;
}

Scenario loadScenarioFile(const std::string& path, const std::vector<std::string>& overrides) {
  return loadScenario(readScenarioFile(path, overrides));
}

}  // namespace kleg
