#pragma once
/// The simulator as the command line reaches it: libkleg_simulate, and
/// MuJoCo and Pinocchio behind it, opened when `kleg simulate` or
/// `kleg mpc --plant mujoco` first needs it rather than mapped at start
/// (core/modules/module_library.h). The command line links
/// kleg_simulate_module, which gives these headers and builds the library,
/// and calls it through this table alone.

#include <memory>
#include <string>

#include "kleg/core/modules/module_library.h"
#include "kleg/core/scenario/scenario.h"
#include "kleg/tools/simulate/simulated_plant.h"

namespace kleg::simulate {

/// libkleg_simulate's entry points (simulate_module.cpp), as the functions of
/// simulation_plan.h, simulate_options.h, simulation.h, simulation_report.h
/// and mujoco_plant.h they are.
struct SimulateModule {
  SimulationPlan (*read_simulation_plan)(const std::string& path);
  void (*validate_options)(const SimulateOptions& options, const SimulationPlan& plan);
  SimulationRun (*simulate_plan)(const SimulationPlan& plan, const std::string& urdf_path,
                                 const SimulateOptions& options);
  std::string (*simulation_csv)(const SimulationPlan& plan, const SimulationRun& run);
  std::string (*simulation_json)(const SimulationPlan& plan, const SimulationRun& run, const SimulateOptions& options);
  std::string (*simulation_summary_text)(const SimulationPlan& plan, const SimulationRun& run);
  /// mpcPlantFault: why a scenario cannot run on MuJoCo as mpc's plant.
  std::string (*mpc_plant_fault)(const Scenario& scenario);
  std::shared_ptr<SimulatedPlant> (*make_mujoco_plant)(std::shared_ptr<const Scenario> scenario,
                                                       const SimulateOptions& options);
};

/// The table; the first call opens the library. Throws ModuleError.
inline const SimulateModule& simulateModule() {
  static const SimulateModule* const module =
      moduleFunction<const SimulateModule*()>(KLEG_SIMULATE_LIBRARY, "kleg_simulate_module")();
  return *module;
}

}  // namespace kleg::simulate
