#pragma once
/// What `kleg simulate` writes (docs/simulate.md, outputs): simulate.csv,
/// one row per recorded sample; simulate.json, the summary; the console's
/// lines.

#include <string>

namespace kleg::simulate {

struct SimulationPlan;
struct SimulateOptions;
struct SimulationRun;

std::string simulationCsv(const SimulationPlan& plan, const SimulationRun& run);
std::string simulationJson(const SimulationPlan& plan, const SimulationRun& run, const SimulateOptions& options);
/// "CoM error max 0.045 m, final 0.029 m; ..." lines, each ending in a newline.
std::string simulationSummaryText(const SimulationPlan& plan, const SimulationRun& run);

}  // namespace kleg::simulate
