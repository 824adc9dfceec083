/// libkleg_simulate's one entry point for the command line (simulate_module.h).

#include "kleg/tools/simulate/simulate_module.h"

#include "kleg/tools/simulate/mujoco_plant.h"
#include "kleg/tools/simulate/simulation_report.h"

namespace kleg::simulate {
namespace {

void validateOptions(const SimulateOptions& options, const SimulationPlan& plan) { options.validate(plan); }

std::shared_ptr<SimulatedPlant> makeMujocoPlant(std::shared_ptr<const Scenario> scenario,
                                                const SimulateOptions& options) {
  return std::make_shared<MujocoPlant>(std::move(scenario), options);
}

}  // namespace
}  // namespace kleg::simulate

extern "C" const kleg::simulate::SimulateModule* kleg_simulate_module() {
  using namespace kleg::simulate;
  static const SimulateModule module{&readSimulationPlan, &validateOptions,       &simulatePlan,
                                     &simulationCsv,      &simulationJson,        &simulationSummaryText,
                                     &mpcPlantFault,      &makeMujocoPlant};
  return &module;
}
